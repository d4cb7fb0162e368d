"""stabkit: stability of rotors on fluid-film bearings.

The public API: film coefficients, python-control models of rotor, film, bush and support,
modal analysis and stability criteria, iso-damping maps, design rules, design files and
the study of a design (``Study(load_design(path)).run(["check", "threshold"])``).
"""

from .lazy import lazy_names
from .version import __version__

#: The public names, by the module that defines them; each module is imported when one of
#: its names is first used, so that ``import stabkit`` stays fast.
_EXPORTS: dict[str, tuple[str, ...]] = {
    "bearing": ("CoefficientTable", "FrequencyTable", "JournalBearing"),
    "design": ("BearingSpec", "Design", "Tolerance", "load_design"),
    "errors": ("CapacityExceeded", "ConvergenceError", "InputError", "JournalContact",
               "SearchRangeError"),
    "film.coefficients": ("FilmCoefficients",),
    "film.geometry": ("BearingGeometry", "Groove", "Lobe"),
    "fluids": ("Gas", "Oil"),
    "models": ("DimensionlessGroups", "RotorBearingSystem", "bush_block",
               "fe_rotor_bearing_model", "fe_rotor_model", "film_block",
               "flexible_support_model", "rigid_support_model", "rotor_block",
               "support_block", "two_bearing_model"),
    "maps": ("IsoDampingMap", "iso_damping_map", "iso_damping_map_si", "rank_hardware"),
    "rules": ("DesignCheck", "RuleResult", "check_design", "evaluate_rules"),
    "support": ("Elastomer", "SqueezeFilmDamper", "SupportHardware"),
    "speed": ("SpeedDependentSystem",),
    "campbell": ("CampbellDiagram", "RootLocus", "campbell_diagram", "support_root_locus"),
    "threshold": ("ThresholdSummary", "threshold_summary"),
    "fe": ("Disk", "FERotor", "LinearBearing", "Material", "Shaft", "Unbalance"),
    "spectrum": ("FullSpectrum", "Orbit", "full_spectrum", "plot_comparison"),
    "transient": ("TransientModel", "TransientResult"),
    "optimize": ("Certificate", "SupportDesign", "design_support", "design_support_si"),
    "rotor": ("RigidRotor",),
    "rigid_modes": ("RigidRotorSystem", "rigid_rotor_modes"),
    "stability": ("ModalAnalysis", "Mode", "RigidRotorThreshold", "RigidSupportCriterion",
                  "ThresholdSpeed", "modal_analysis", "rigid_rotor_threshold",
                  "rigid_support_criterion", "threshold_speed", "whirl_consistent_mode"),
    "study": ("Study", "StudyResult", "run"),
}

_MODULE_OF = {name: module for module, names in _EXPORTS.items() for name in names}

__all__ = ["__version__", *_MODULE_OF]


__getattr__, __dir__ = lazy_names(__name__, _MODULE_OF, globals())
