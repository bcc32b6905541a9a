# Scenario family (format: shipstudy/evaluation/families.py). Local frame: metres, x east, y north;
# headings in degrees clockwise from north; speeds in m/s.
family: overtaking
description: >-
  Own ship comes up from astern on a slower ship (3-5 m/s) 0.9-1.5 km ahead on the same
  course; as the overtaking vessel she must keep out of the way (COLREGs rule 13).
thesis: "§5.3.1, fig. 5.5 (b): overtaking"
expect: [overtaking]
base:
  agent: {position: [0, 0], heading: 0, speed: 9.26, destination: [0, 4500]}
  vessels:
    - {name: slower ship ahead, position: [0, 1200], heading: 0, speed: 4.0}
  max_steps: 1300
variants:
  - {ships: [0], speed: [3.0, 5.0]}
  - {ships: [0], advance: [-300, 300]}
  - {ships: [0], lateral: [-80, 80]}
  - {ships: [0], turn: [-3, 3]}
  - {ships: [agent], turn: [-2, 2]}
  - {rotate: [0, 360]}
require: {dcpa_below: 300}
