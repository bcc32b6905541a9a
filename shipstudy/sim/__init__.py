"""The ship simulator: dynamics, batched world, scenarios, rewards, renderer and gymnasium env;
one agent's episode in it, recorded (``episode``); the channel cut from the chart (``charts``,
``maps``) and the figures of the world (``plots``)."""
