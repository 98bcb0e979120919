"""Contains all the data models used in inputs/outputs"""

from .bit import Bit
from .bit_force import BitForce
from .case import Case
from .collar import Collar
from .constraints import Constraints
from .distribution import Distribution
from .distribution_kind import DistributionKind
from .distributions import Distributions
from .drill_pipe import DrillPipe
from .error_body import ErrorBody
from .error_item import ErrorItem
from .get_job_report_format_type_0 import GetJobReportFormatType0
from .grid import Grid
from .health import Health
from .hwdp import Hwdp
from .imported_case import ImportedCase
from .job_detail import JobDetail
from .job_detail_kind import JobDetailKind
from .job_detail_result_type_0 import JobDetailResultType0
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
from .natural_frequencies import NaturalFrequencies
from .operation import Operation
from .optimize_request import OptimizeRequest
from .optimize_request_objective import OptimizeRequestObjective
from .options import Options
from .positive_bounds import PositiveBounds
from .progress import Progress
from .progress_unit import ProgressUnit
from .quantity import Quantity
from .resonance import Resonance
from .resonance_check import ResonanceCheck
from .resonance_margin import ResonanceMargin
from .samples import Samples
from .shock_sub import ShockSub
from .side_force_window import SideForceWindow
from .simulation import Simulation
from .simulation_result import SimulationResult
from .simulation_result_input import SimulationResultInput
from .simulation_result_series_type_0 import SimulationResultSeriesType0
from .simulation_result_spectral_peaks_hz import SimulationResultSpectralPeaksHz
from .simulation_result_stats import SimulationResultStats
from .span_contact import SpanContact
from .span_static import SpanStatic
from .stabilizer import Stabilizer
from .stabilizer_bounds import StabilizerBounds
from .static_state import StaticState
from .support_force import SupportForce
from .sweep_request import SweepRequest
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
    "Collar",
    "Constraints",
    "Distribution",
    "DistributionKind",
    "Distributions",
    "DrillPipe",
    "ErrorBody",
    "ErrorItem",
    "GetJobReportFormatType0",
    "Grid",
    "Health",
    "Hwdp",
    "ImportedCase",
    "JobDetail",
    "JobDetailKind",
    "JobDetailResultType0",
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
    "NaturalFrequencies",
    "Operation",
    "OptimizeRequest",
    "OptimizeRequestObjective",
    "Options",
    "PositiveBounds",
    "Progress",
    "ProgressUnit",
    "Quantity",
    "Resonance",
    "ResonanceCheck",
    "ResonanceMargin",
    "Samples",
    "ShockSub",
    "SideForceWindow",
    "Simulation",
    "SimulationResult",
    "SimulationResultInput",
    "SimulationResultSeriesType0",
    "SimulationResultSpectralPeaksHz",
    "SimulationResultStats",
    "SpanContact",
    "SpanStatic",
    "Stabilizer",
    "StabilizerBounds",
    "StaticState",
    "SupportForce",
    "SweepRequest",
    "TubularImport",
    "TubularImportWell",
    "Uncertainty",
    "UncertaintyMargins",
    "UncertaintyStatistic",
    "VardTool",
    "Variables",
    "Wellbore",
)
