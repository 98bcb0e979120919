from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Literal, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.optimization_result_status import OptimizationResultStatus, check_optimization_result_status
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.case import Case
    from ..models.design import Design
    from ..models.evaluation_record import EvaluationRecord
    from ..models.infeasibility import Infeasibility
    from ..models.objective import Objective
    from ..models.optimization_work import OptimizationWork
    from ..models.resonance_margin import ResonanceMargin
    from ..models.simulation_result import SimulationResult


T = TypeVar("T", bound="OptimizationResult")


@_attrs_define
class OptimizationResult:
    """
    Attributes:
        baseline (None | SimulationResult): Full simulation of the request's case; null when it cannot be simulated.
        baseline_design (Design): Values of the request's design variables (absent ones null or empty).
        case (Case): A drillstring case: wellbore, string from the bit upward, operation and settings.
        design (Design): Values of the request's design variables (absent ones null or empty).
        evaluations (list[EvaluationRecord]): Every fully simulated design, in order.
        infeasibility (Infeasibility | None): The binding constraint when none can be met; null otherwise.
        ipopt_status (str): Of the last IPOPT run on the surrogate (text).
        iterations (int): IPOPT iterations, all runs (count).
        margins (list[ResonanceMargin]): Every resonance margin of the request at the design.
        message (str): What happened, in words (text).
        objective (Objective): What was minimised, and its values at the design.
        optimized (None | SimulationResult): Full simulation of the design; null when it cannot be simulated.
        status (OptimizationResultStatus): How the search ended (text): optimal, the design is free of wellbore contact
            with every constraint met (nothing can do better); converged, the best simulated design, the search stopped
            early because its surrogate settled there and predicted its last designs within their stated uncertainty (the
            message gives the evidence; not a proof); max_evaluations, the evaluation budget ran out first (the best
            simulated design); infeasible, no design in the box meets the constraints (the closest is reported,
            infeasibility says why); time_limit, the time limit came first; failed, no design could be simulated.
        success (bool): status is optimal or converged.
        wall_time_s (float): Wall time of the optimization, s.
        work (OptimizationWork):
        kind (Literal['optimization'] | Unset): The result's kind (text). Default: 'optimization'.
        units (Literal['si'] | Unset): The figures are in SI, the unit their field names say (text). Default: 'si'.
    """

    baseline: None | SimulationResult
    baseline_design: Design
    case: Case
    design: Design
    evaluations: list[EvaluationRecord]
    infeasibility: Infeasibility | None
    ipopt_status: str
    iterations: int
    margins: list[ResonanceMargin]
    message: str
    objective: Objective
    optimized: None | SimulationResult
    status: OptimizationResultStatus
    success: bool
    wall_time_s: float
    work: OptimizationWork
    kind: Literal["optimization"] | Unset = "optimization"
    units: Literal["si"] | Unset = "si"
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.infeasibility import Infeasibility  # noqa: PLC0415
        from ..models.simulation_result import SimulationResult  # noqa: PLC0415

        baseline: dict[str, Any] | None
        if isinstance(self.baseline, SimulationResult):
            baseline = self.baseline.to_dict()
        else:
            baseline = self.baseline

        baseline_design = self.baseline_design.to_dict()

        case = self.case.to_dict()

        design = self.design.to_dict()

        evaluations = []
        for evaluations_item_data in self.evaluations:
            evaluations_item = evaluations_item_data.to_dict()
            evaluations.append(evaluations_item)

        infeasibility: dict[str, Any] | None
        if isinstance(self.infeasibility, Infeasibility):
            infeasibility = self.infeasibility.to_dict()
        else:
            infeasibility = self.infeasibility

        ipopt_status = self.ipopt_status

        iterations = self.iterations

        margins = []
        for margins_item_data in self.margins:
            margins_item = margins_item_data.to_dict()
            margins.append(margins_item)

        message = self.message

        objective = self.objective.to_dict()

        optimized: dict[str, Any] | None
        if isinstance(self.optimized, SimulationResult):
            optimized = self.optimized.to_dict()
        else:
            optimized = self.optimized

        status: str = self.status

        success = self.success

        wall_time_s = self.wall_time_s

        work = self.work.to_dict()

        kind = self.kind

        units = self.units

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "baseline": baseline,
                "baseline_design": baseline_design,
                "case": case,
                "design": design,
                "evaluations": evaluations,
                "infeasibility": infeasibility,
                "ipopt_status": ipopt_status,
                "iterations": iterations,
                "margins": margins,
                "message": message,
                "objective": objective,
                "optimized": optimized,
                "status": status,
                "success": success,
                "wall_time_s": wall_time_s,
                "work": work,
            }
        )
        if kind is not UNSET:
            field_dict["kind"] = kind
        if units is not UNSET:
            field_dict["units"] = units

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.case import Case  # noqa: PLC0415
        from ..models.design import Design  # noqa: PLC0415
        from ..models.evaluation_record import EvaluationRecord  # noqa: PLC0415
        from ..models.infeasibility import Infeasibility  # noqa: PLC0415
        from ..models.objective import Objective  # noqa: PLC0415
        from ..models.optimization_work import OptimizationWork  # noqa: PLC0415
        from ..models.resonance_margin import ResonanceMargin  # noqa: PLC0415
        from ..models.simulation_result import SimulationResult  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_baseline(data: object) -> None | SimulationResult:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                baseline_type_0 = SimulationResult.from_dict(data)

                return baseline_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SimulationResult, data)

        baseline = _parse_baseline(d.pop("baseline"))

        baseline_design = Design.from_dict(d.pop("baseline_design"))

        case = Case.from_dict(d.pop("case"))

        design = Design.from_dict(d.pop("design"))

        evaluations = []
        _evaluations = d.pop("evaluations")
        for evaluations_item_data in _evaluations:
            evaluations_item = EvaluationRecord.from_dict(evaluations_item_data)

            evaluations.append(evaluations_item)

        def _parse_infeasibility(data: object) -> Infeasibility | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                infeasibility_type_0 = Infeasibility.from_dict(data)

                return infeasibility_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Infeasibility | None, data)

        infeasibility = _parse_infeasibility(d.pop("infeasibility"))

        ipopt_status = d.pop("ipopt_status")

        iterations = d.pop("iterations")

        margins = []
        _margins = d.pop("margins")
        for margins_item_data in _margins:
            margins_item = ResonanceMargin.from_dict(margins_item_data)

            margins.append(margins_item)

        message = d.pop("message")

        objective = Objective.from_dict(d.pop("objective"))

        def _parse_optimized(data: object) -> None | SimulationResult:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                optimized_type_0 = SimulationResult.from_dict(data)

                return optimized_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SimulationResult, data)

        optimized = _parse_optimized(d.pop("optimized"))

        status = check_optimization_result_status(d.pop("status"))

        success = d.pop("success")

        wall_time_s = d.pop("wall_time_s")

        work = OptimizationWork.from_dict(d.pop("work"))

        kind = cast(Literal["optimization"] | Unset, d.pop("kind", UNSET))
        if kind != "optimization" and not isinstance(kind, Unset):
            raise ValueError(f"kind must match const 'optimization', got '{kind}'")

        units = cast(Literal["si"] | Unset, d.pop("units", UNSET))
        if units != "si" and not isinstance(units, Unset):
            raise ValueError(f"units must match const 'si', got '{units}'")

        optimization_result = cls(
            baseline=baseline,
            baseline_design=baseline_design,
            case=case,
            design=design,
            evaluations=evaluations,
            infeasibility=infeasibility,
            ipopt_status=ipopt_status,
            iterations=iterations,
            margins=margins,
            message=message,
            objective=objective,
            optimized=optimized,
            status=status,
            success=success,
            wall_time_s=wall_time_s,
            work=work,
            kind=kind,
            units=units,
        )

        optimization_result.additional_properties = d
        return optimization_result

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
