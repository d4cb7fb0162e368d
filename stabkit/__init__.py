"""stabkit: stability of rotors on fluid-film bearings.

The public API: film coefficients, python-control models of rotor, film, bush and support,
modal analysis and stability criteria, iso-damping maps, design rules, design files and
the study of a design (``Study(load_design(path)).run(["check", "threshold"])``).
"""

from .bearing import CoefficientTable, FrequencyTable, JournalBearing
from .design import BearingSpec, Design, load_design
from .errors import ConvergenceError, InputError, JournalContact, SearchRangeError
from .film.coefficients import FilmCoefficients
from .film.geometry import BearingGeometry, Groove, Lobe
from .fluids import Gas, Oil
from .models import (DimensionlessGroups, RotorBearingSystem, bush_block,
                     fe_rotor_bearing_model, fe_rotor_model, film_block,
                     flexible_support_model, rigid_support_model, rotor_block, support_block,
                     two_bearing_model)
from .maps import IsoDampingMap, iso_damping_map, iso_damping_map_si, rank_hardware
from .rules import DesignCheck, RuleResult, check_design, evaluate_rules
from .support import Elastomer, SqueezeFilmDamper, SupportHardware
from .speed import SpeedDependentSystem
from .campbell import CampbellDiagram, RootLocus, campbell_diagram, support_root_locus
from .threshold import ThresholdSummary, threshold_summary
from .fe import Disk, FERotor, LinearBearing, Material, Shaft, Unbalance
from .spectrum import FullSpectrum, Orbit, full_spectrum, plot_comparison
from .transient import TransientModel, TransientResult
from .optimize import Certificate, SupportDesign, design_support, design_support_si
from .rotor import RigidRotor
from .rigid_modes import RigidRotorSystem, rigid_rotor_modes
from .stability import (ModalAnalysis, Mode, RigidRotorThreshold, RigidSupportCriterion,
                        ThresholdSpeed, modal_analysis, rigid_rotor_threshold,
                        rigid_support_criterion, threshold_speed, whirl_consistent_mode)

from .study import Study, StudyResult, run
from .version import __version__

__all__ = [
    "__version__", "ConvergenceError", "InputError", "JournalContact", "SearchRangeError",
    "FilmCoefficients",
    "DimensionlessGroups", "RotorBearingSystem", "bush_block", "film_block",
    "flexible_support_model", "rigid_support_model", "rotor_block", "support_block",
    "ModalAnalysis", "Mode", "RigidRotorThreshold", "RigidSupportCriterion",
    "modal_analysis", "rigid_rotor_threshold", "rigid_support_criterion",
    "IsoDampingMap", "iso_damping_map", "iso_damping_map_si",
    "DesignCheck", "RuleResult", "check_design", "evaluate_rules",
    "BearingSpec", "Design", "load_design", "Study", "StudyResult", "run",
    "BearingGeometry", "Groove", "Lobe", "Oil", "JournalBearing", "CoefficientTable",
    "Gas", "FrequencyTable", "SqueezeFilmDamper", "ThresholdSpeed", "threshold_speed",
    "whirl_consistent_mode", "Elastomer", "SupportHardware", "rank_hardware",
    "SpeedDependentSystem", "CampbellDiagram", "RootLocus", "campbell_diagram",
    "support_root_locus", "ThresholdSummary", "threshold_summary",
    "RigidRotor", "RigidRotorSystem", "rigid_rotor_modes", "two_bearing_model",
    "Certificate", "SupportDesign", "design_support", "design_support_si",
    "Disk", "FERotor", "LinearBearing", "Material", "Shaft", "fe_rotor_bearing_model",
    "fe_rotor_model", "FullSpectrum", "Orbit", "full_spectrum", "plot_comparison",
    "TransientModel", "TransientResult", "Unbalance",
]
