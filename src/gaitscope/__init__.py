"""GaitScope: gait analysis with body-worn inertial sensors.

>>> import gaitscope
>>> rec = gaitscope.read("GaitWatch_1301_030214_1110.mat")   # doctest: +SKIP
>>> result = gaitscope.process(rec)                          # doctest: +SKIP
>>> result.signal("right_shank/pitch/kf").name               # doctest: +SKIP
'Pitch-KF-Right Shank'
"""

from gaitscope._version import __version__
from gaitscope.exceptions import GaitScopeError
from gaitscope.pipeline import ProcessingConfig, Result, process
from gaitscope.readers import read
from gaitscope.recording import Recording

__all__ = [
    "GaitScopeError",
    "ProcessingConfig",
    "Recording",
    "Result",
    "__version__",
    "process",
    "read",
]
