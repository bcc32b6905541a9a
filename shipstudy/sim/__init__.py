"""The ship simulator: dynamics, batched world, scenarios, rewards, renderer and gymnasium env."""
