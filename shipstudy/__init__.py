"""shipstudy: learning to steer a ship by imitation, a reproducible study of Landais's thesis.

Importing the package fixes the CPU arithmetic (:mod:`shipstudy.determinism`) and registers the
gymnasium environment ``shipstudy/ShipNavigation-v0``.
"""

from shipstudy import determinism

determinism.apply()  # before anything imports torch

from gymnasium.envs.registration import register, registry  # noqa: E402

__version__ = "0.1.0"

ENV_ID = "shipstudy/ShipNavigation-v0"

if ENV_ID not in registry:
    register(id=ENV_ID, entry_point="shipstudy.sim.env:ShipNavigationEnv", max_episode_steps=6000)
