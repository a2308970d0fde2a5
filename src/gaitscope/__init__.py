"""GaitScope: gait analysis with body-worn inertial sensors.

>>> import gaitscope
>>> rec = gaitscope.read("GaitWatch_1301_030214_1110.mat")   # doctest: +SKIP
>>> rec.raw("right_shank", "acc").axes                          # doctest: +SKIP
('x', 'z')
"""

from gaitscope._version import __version__
from gaitscope.exceptions import GaitScopeError
from gaitscope.readers import read
from gaitscope.recording import Recording

__all__ = ["GaitScopeError", "Recording", "__version__", "read"]
