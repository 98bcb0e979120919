from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.bit import Bit
    from ..models.collar import Collar
    from ..models.drill_pipe import DrillPipe
    from ..models.hwdp import Hwdp
    from ..models.operation import Operation
    from ..models.resonance import Resonance
    from ..models.shock_sub import ShockSub
    from ..models.simulation import Simulation
    from ..models.stabilizer import Stabilizer
    from ..models.vard_tool import VardTool
    from ..models.wellbore import Wellbore


T = TypeVar("T", bound="Case")


@_attrs_define
class Case:
    """A drillstring case: wellbore, string from the bit upward, operation and settings.

    Attributes:
        name (str): Short case name (text).
        operation (Operation): Operating point at the bit and the rotary table.
        string (list[Bit | Collar | DrillPipe | Hwdp | ShockSub | Stabilizer | VardTool]): Components from the bit
            upward; each has its own lengths in m.
        wellbore (Wellbore): The hole, the mud and the formation around the string.
        description (str | Unset): Free description of the case (text). Default: ''.
        resonance (Resonance | Unset): Resonance-avoidance settings; every field has a default.
        schema_version (Literal[1] | Unset): Case document version (1). Default: 1.
        simulation (Simulation | Unset): Transient simulation settings; every field has a default.
    """

    name: str
    operation: Operation
    string: list[Bit | Collar | DrillPipe | Hwdp | ShockSub | Stabilizer | VardTool]
    wellbore: Wellbore
    description: str | Unset = ""
    resonance: Resonance | Unset = UNSET
    schema_version: Literal[1] | Unset = 1
    simulation: Simulation | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.bit import Bit  # noqa: PLC0415
        from ..models.collar import Collar  # noqa: PLC0415
        from ..models.hwdp import Hwdp  # noqa: PLC0415
        from ..models.shock_sub import ShockSub  # noqa: PLC0415
        from ..models.stabilizer import Stabilizer  # noqa: PLC0415
        from ..models.vard_tool import VardTool  # noqa: PLC0415

        name = self.name

        operation = self.operation.to_dict()

        string = []
        for string_item_data in self.string:
            string_item: dict[str, Any]
            if isinstance(string_item_data, Bit):
                string_item = string_item_data.to_dict()
            elif isinstance(string_item_data, VardTool):
                string_item = string_item_data.to_dict()
            elif isinstance(string_item_data, ShockSub):
                string_item = string_item_data.to_dict()
            elif isinstance(string_item_data, Stabilizer):
                string_item = string_item_data.to_dict()
            elif isinstance(string_item_data, Collar):
                string_item = string_item_data.to_dict()
            elif isinstance(string_item_data, Hwdp):
                string_item = string_item_data.to_dict()
            else:
                string_item = string_item_data.to_dict()

            string.append(string_item)

        wellbore = self.wellbore.to_dict()

        description = self.description

        resonance: dict[str, Any] | Unset = UNSET
        if not isinstance(self.resonance, Unset):
            resonance = self.resonance.to_dict()

        schema_version = self.schema_version

        simulation: dict[str, Any] | Unset = UNSET
        if not isinstance(self.simulation, Unset):
            simulation = self.simulation.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "name": name,
                "operation": operation,
                "string": string,
                "wellbore": wellbore,
            }
        )
        if description is not UNSET:
            field_dict["description"] = description
        if resonance is not UNSET:
            field_dict["resonance"] = resonance
        if schema_version is not UNSET:
            field_dict["schema_version"] = schema_version
        if simulation is not UNSET:
            field_dict["simulation"] = simulation

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.bit import Bit  # noqa: PLC0415
        from ..models.collar import Collar  # noqa: PLC0415
        from ..models.drill_pipe import DrillPipe  # noqa: PLC0415
        from ..models.hwdp import Hwdp  # noqa: PLC0415
        from ..models.operation import Operation  # noqa: PLC0415
        from ..models.resonance import Resonance  # noqa: PLC0415
        from ..models.shock_sub import ShockSub  # noqa: PLC0415
        from ..models.simulation import Simulation  # noqa: PLC0415
        from ..models.stabilizer import Stabilizer  # noqa: PLC0415
        from ..models.vard_tool import VardTool  # noqa: PLC0415
        from ..models.wellbore import Wellbore  # noqa: PLC0415

        d = dict(src_dict)
        name = d.pop("name")

        operation = Operation.from_dict(d.pop("operation"))

        string = []
        _string = d.pop("string")
        for string_item_data in _string:

            def _parse_string_item(data: object) -> Bit | Collar | DrillPipe | Hwdp | ShockSub | Stabilizer | VardTool:
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    string_item_type_0 = Bit.from_dict(data)

                    return string_item_type_0
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    string_item_type_1 = VardTool.from_dict(data)

                    return string_item_type_1
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    string_item_type_2 = ShockSub.from_dict(data)

                    return string_item_type_2
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    string_item_type_3 = Stabilizer.from_dict(data)

                    return string_item_type_3
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    string_item_type_4 = Collar.from_dict(data)

                    return string_item_type_4
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    string_item_type_5 = Hwdp.from_dict(data)

                    return string_item_type_5
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                if not isinstance(data, dict):
                    raise TypeError()
                string_item_type_6 = DrillPipe.from_dict(data)

                return string_item_type_6

            string_item = _parse_string_item(string_item_data)

            string.append(string_item)

        wellbore = Wellbore.from_dict(d.pop("wellbore"))

        description = d.pop("description", UNSET)

        _resonance = d.pop("resonance", UNSET)
        resonance: Resonance | Unset
        if isinstance(_resonance, Unset):
            resonance = UNSET
        else:
            resonance = Resonance.from_dict(_resonance)

        schema_version = cast(Literal[1] | Unset, d.pop("schema_version", UNSET))
        if schema_version != 1 and not isinstance(schema_version, Unset):
            raise ValueError(f"schema_version must match const 1, got '{schema_version}'")

        _simulation = d.pop("simulation", UNSET)
        simulation: Simulation | Unset
        if isinstance(_simulation, Unset):
            simulation = UNSET
        else:
            simulation = Simulation.from_dict(_simulation)

        case = cls(
            name=name,
            operation=operation,
            string=string,
            wellbore=wellbore,
            description=description,
            resonance=resonance,
            schema_version=schema_version,
            simulation=simulation,
        )

        return case
