"""One App class per notebook; each owns its widgets and state. Display ``App().widget``."""

from .defect_app import DefectSpectraApp
from .gyroscopic_app import GyroscopicApp
from .hertz_app import HertzContactApp
from .jeffcott_app import JeffcottApp
from .kinematics_app import BearingKinematicsApp
from .load_app import LoadDistributionApp
from .runup_app import RunupApp
from .support_app import SupportModelsApp

__all__ = [
    "BearingKinematicsApp",
    "DefectSpectraApp",
    "GyroscopicApp",
    "HertzContactApp",
    "JeffcottApp",
    "LoadDistributionApp",
    "RunupApp",
    "SupportModelsApp",
]
