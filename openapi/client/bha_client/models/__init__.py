"""Contains all the data models used in inputs/outputs"""

from .bit import Bit
from .bit_force import BitForce
from .case import Case
from .checked_frequencies import CheckedFrequencies
from .collar import Collar
from .constraints import Constraints
from .design import Design
from .distribution import Distribution
from .distribution_kind import DistributionKind
from .distributions import Distributions
from .drill_pipe import DrillPipe
from .error_body import ErrorBody
from .error_item import ErrorItem
from .evaluation_record import EvaluationRecord
from .excitation import Excitation
from .excitation_kind import ExcitationKind
from .field_units_result import FieldUnitsResult
from .field_units_result_kind import FieldUnitsResultKind
from .get_job_report_format_type_0 import GetJobReportFormatType0
from .get_job_report_units_type_0 import GetJobReportUnitsType0
from .get_job_units_type_0 import GetJobUnitsType0
from .grid import Grid
from .grid_point_statistics import GridPointStatistics
from .grid_point_statistics_grid_point import GridPointStatisticsGridPoint
from .health import Health
from .health_spool import HealthSpool
from .hwdp import Hwdp
from .imported_case import ImportedCase
from .infeasibility import Infeasibility
from .infeasibility_constraint import InfeasibilityConstraint
from .infeasibility_family_type_0 import InfeasibilityFamilyType0
from .job_detail import JobDetail
from .job_detail_kind import JobDetailKind
from .job_detail_status import JobDetailStatus
from .job_page import JobPage
from .job_summary import JobSummary
from .job_summary_kind import JobSummaryKind
from .job_summary_status import JobSummaryStatus
from .list_jobs_kind_type_0 import ListJobsKindType0
from .list_jobs_status_type_0 import ListJobsStatusType0
from .mode_shapes import ModeShapes
from .modes_result import ModesResult
from .modes_result_stats import ModesResultStats
from .modes_units import ModesUnits
from .natural_frequencies import NaturalFrequencies
from .objective import Objective
from .objective_quantity import ObjectiveQuantity
from .objective_statistic import ObjectiveStatistic
from .operation import Operation
from .optimization_result import OptimizationResult
from .optimization_result_status import OptimizationResultStatus
from .optimization_work import OptimizationWork
from .optimize_request import OptimizeRequest
from .optimize_request_objective import OptimizeRequestObjective
from .optimize_request_units import OptimizeRequestUnits
from .options import Options
from .point_contact import PointContact
from .positive_bounds import PositiveBounds
from .progress import Progress
from .progress_unit import ProgressUnit
from .quantity import Quantity
from .resonance import Resonance
from .resonance_check import ResonanceCheck
from .resonance_margin import ResonanceMargin
from .resonance_margin_family import ResonanceMarginFamily
from .samples import Samples
from .series import Series
from .severity_statistics import SeverityStatistics
from .shock_sub import ShockSub
from .side_force_bounds import SideForceBounds
from .side_force_window import SideForceWindow
from .simulate_units import SimulateUnits
from .simulation import Simulation
from .simulation_result import SimulationResult
from .simulation_result_spectral_peaks_hz import SimulationResultSpectralPeaksHz
from .simulation_result_stats import SimulationResultStats
from .span_contact import SpanContact
from .span_series import SpanSeries
from .span_static import SpanStatic
from .stabilizer import Stabilizer
from .stabilizer_bounds import StabilizerBounds
from .stabilizer_position import StabilizerPosition
from .static_state import StaticState
from .support_force import SupportForce
from .surrogate_minimum import SurrogateMinimum
from .sweep_options import SweepOptions
from .sweep_point import SweepPoint
from .sweep_point_inputs import SweepPointInputs
from .sweep_request import SweepRequest
from .sweep_request_units import SweepRequestUnits
from .sweep_result import SweepResult
from .sweep_result_grid import SweepResultGrid
from .sweep_work import SweepWork
from .tubular_import import TubularImport
from .tubular_import_well import TubularImportWell
from .uncertainty import Uncertainty
from .uncertainty_margins import UncertaintyMargins
from .uncertainty_statistic import UncertaintyStatistic
from .vard_tool import VardTool
from .variables import Variables
from .wellbore import Wellbore

__all__ = (
    "Bit",
    "BitForce",
    "Case",
    "CheckedFrequencies",
    "Collar",
    "Constraints",
    "Design",
    "Distribution",
    "DistributionKind",
    "Distributions",
    "DrillPipe",
    "ErrorBody",
    "ErrorItem",
    "EvaluationRecord",
    "Excitation",
    "ExcitationKind",
    "FieldUnitsResult",
    "FieldUnitsResultKind",
    "GetJobReportFormatType0",
    "GetJobReportUnitsType0",
    "GetJobUnitsType0",
    "Grid",
    "GridPointStatistics",
    "GridPointStatisticsGridPoint",
    "Health",
    "HealthSpool",
    "Hwdp",
    "ImportedCase",
    "Infeasibility",
    "InfeasibilityConstraint",
    "InfeasibilityFamilyType0",
    "JobDetail",
    "JobDetailKind",
    "JobDetailStatus",
    "JobPage",
    "JobSummary",
    "JobSummaryKind",
    "JobSummaryStatus",
    "ListJobsKindType0",
    "ListJobsStatusType0",
    "ModeShapes",
    "ModesResult",
    "ModesResultStats",
    "ModesUnits",
    "NaturalFrequencies",
    "Objective",
    "ObjectiveQuantity",
    "ObjectiveStatistic",
    "Operation",
    "OptimizationResult",
    "OptimizationResultStatus",
    "OptimizationWork",
    "OptimizeRequest",
    "OptimizeRequestObjective",
    "OptimizeRequestUnits",
    "Options",
    "PointContact",
    "PositiveBounds",
    "Progress",
    "ProgressUnit",
    "Quantity",
    "Resonance",
    "ResonanceCheck",
    "ResonanceMargin",
    "ResonanceMarginFamily",
    "Samples",
    "Series",
    "SeverityStatistics",
    "ShockSub",
    "SideForceBounds",
    "SideForceWindow",
    "SimulateUnits",
    "Simulation",
    "SimulationResult",
    "SimulationResultSpectralPeaksHz",
    "SimulationResultStats",
    "SpanContact",
    "SpanSeries",
    "SpanStatic",
    "Stabilizer",
    "StabilizerBounds",
    "StabilizerPosition",
    "StaticState",
    "SupportForce",
    "SurrogateMinimum",
    "SweepOptions",
    "SweepPoint",
    "SweepPointInputs",
    "SweepRequest",
    "SweepRequestUnits",
    "SweepResult",
    "SweepResultGrid",
    "SweepWork",
    "TubularImport",
    "TubularImportWell",
    "Uncertainty",
    "UncertaintyMargins",
    "UncertaintyStatistic",
    "VardTool",
    "Variables",
    "Wellbore",
)
