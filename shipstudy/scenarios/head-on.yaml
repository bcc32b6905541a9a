# Scenario family (format: shipstudy/evaluation/families.py). Local frame: metres, x east, y north;
# headings in degrees clockwise from north; speeds in m/s.
family: head-on
description: >-
  A ship on a reciprocal course (within 3 deg) 6.5 km ahead, at most 150 m off own track;
  both should alter to starboard and pass port to port (COLREGs rule 14).
thesis: "§5.3.1, fig. 5.5 (c): head-on"
expect: [head-on]
base:
  agent: {position: [0, 0], heading: 0, speed: 9.26, destination: [0, 5500]}
  vessels:
    - {name: ship on a reciprocal course, position: [0, 6500], heading: 180, speed: 6.0}
  max_steps: 1500
variants:
  - {ships: [0], lateral: [-150, 150]}
  - {ships: [0], turn: [-3, 3], pivot_s: 426}   # about the nominal meeting point
  - {ships: [0], speed: [5.0, 7.0]}
  - {ships: [agent], turn: [-2, 2]}
  - {rotate: [0, 360]}
require: {dcpa_below: 400}
