"""One App class per notebook; each owns its widgets and state. Display ``App().widget``.

The apps are imported on first use (``from rotorlab.ui import HertzContactApp`` imports the
Hertz app only): under Voilà every page view is a new kernel, and an app that needs no time
simulation should not pay numba's ~70 MB and its import time for the apps that do.
"""

from .._lazy import lazy_names

_APPS = {
    "BearingKinematicsApp": "kinematics_app",
    "DefectSpectraApp": "defect_app",
    "GyroscopicApp": "gyroscopic_app",
    "HertzContactApp": "hertz_app",
    "JeffcottApp": "jeffcott_app",
    "LoadDistributionApp": "load_app",
    "RunupApp": "runup_app",
    "SupportModelsApp": "support_app",
}

__all__ = sorted(_APPS)
__getattr__, __dir__ = lazy_names(__name__, _APPS, globals())
