from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.uncertainty_margins import UncertaintyMargins, check_uncertainty_margins
from ..models.uncertainty_statistic import UncertaintyStatistic, check_uncertainty_statistic
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.distribution import Distribution
    from ..models.distributions import Distributions


T = TypeVar("T", bound="Uncertainty")


@_attrs_define
class Uncertainty:
    """What the design must be robust to: the formation and mud (the sweeps' distributions)
    and where the stabilizers really land. The same draws serve every design (common random
    numbers), so designs are compared on one sample.

        Attributes:
            count (int | Unset): Samples per design (count). Default: 8.
            distributions (Distributions | Unset): The uncertain inputs (SI units of the case fields of the same name).
            margins (UncertaintyMargins | Unset): Resonance margins, spacing and bit-force floor met at every sample, or at
                the nominal case only (text). Default: 'every_sample'.
            seed (int | Unset): Seed of the sample (>= 0). Default: 0.
            stabilizer_placement_m (Distribution | None | Unset): Offset of each moved stabilizer's centre from its design
                height, m, drawn for each stabilizer apart (e.g. uniform -0.3 to 0.3).
            statistic (UncertaintyStatistic | Unset): What is minimised: the sample's mean or 90th percentile of the
                objective's severity (text). Default: 'p90'.
    """

    count: int | Unset = 8
    distributions: Distributions | Unset = UNSET
    margins: UncertaintyMargins | Unset = "every_sample"
    seed: int | Unset = 0
    stabilizer_placement_m: Distribution | None | Unset = UNSET
    statistic: UncertaintyStatistic | Unset = "p90"

    def to_dict(self) -> dict[str, Any]:
        from ..models.distribution import Distribution  # noqa: PLC0415

        count = self.count

        distributions: dict[str, Any] | Unset = UNSET
        if not isinstance(self.distributions, Unset):
            distributions = self.distributions.to_dict()

        margins: str | Unset = UNSET
        if not isinstance(self.margins, Unset):
            margins = self.margins

        seed = self.seed

        stabilizer_placement_m: dict[str, Any] | None | Unset
        if isinstance(self.stabilizer_placement_m, Unset):
            stabilizer_placement_m = UNSET
        elif isinstance(self.stabilizer_placement_m, Distribution):
            stabilizer_placement_m = self.stabilizer_placement_m.to_dict()
        else:
            stabilizer_placement_m = self.stabilizer_placement_m

        statistic: str | Unset = UNSET
        if not isinstance(self.statistic, Unset):
            statistic = self.statistic

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if count is not UNSET:
            field_dict["count"] = count
        if distributions is not UNSET:
            field_dict["distributions"] = distributions
        if margins is not UNSET:
            field_dict["margins"] = margins
        if seed is not UNSET:
            field_dict["seed"] = seed
        if stabilizer_placement_m is not UNSET:
            field_dict["stabilizer_placement_m"] = stabilizer_placement_m
        if statistic is not UNSET:
            field_dict["statistic"] = statistic

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.distribution import Distribution  # noqa: PLC0415
        from ..models.distributions import Distributions  # noqa: PLC0415

        d = dict(src_dict)
        count = d.pop("count", UNSET)

        _distributions = d.pop("distributions", UNSET)
        distributions: Distributions | Unset
        if isinstance(_distributions, Unset):
            distributions = UNSET
        else:
            distributions = Distributions.from_dict(_distributions)

        _margins = d.pop("margins", UNSET)
        margins: UncertaintyMargins | Unset
        if isinstance(_margins, Unset):
            margins = UNSET
        else:
            margins = check_uncertainty_margins(_margins)

        seed = d.pop("seed", UNSET)

        def _parse_stabilizer_placement_m(data: object) -> Distribution | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                stabilizer_placement_m_type_0 = Distribution.from_dict(data)

                return stabilizer_placement_m_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Distribution | None | Unset, data)

        stabilizer_placement_m = _parse_stabilizer_placement_m(d.pop("stabilizer_placement_m", UNSET))

        _statistic = d.pop("statistic", UNSET)
        statistic: UncertaintyStatistic | Unset
        if isinstance(_statistic, Unset):
            statistic = UNSET
        else:
            statistic = check_uncertainty_statistic(_statistic)

        uncertainty = cls(
            count=count,
            distributions=distributions,
            margins=margins,
            seed=seed,
            stabilizer_placement_m=stabilizer_placement_m,
            statistic=statistic,
        )

        return uncertainty
