# Scenario family (format: shipstudy/evaluation/families.py). Local frame: metres, x east, y north;
# headings in degrees clockwise from north; speeds in m/s.
family: overtaken
description: >-
  A faster ship (12-13.5 m/s) comes up 1.3-1.7 km astern on the same course. She should keep
  out of the way (rule 13), but the traffic here never manoeuvres, so own ship, the stand-on
  vessel, must finally act to avoid her (rule 17(b)).
thesis: "§5.3.1, fig. 5.5 (b): being overtaken"
expect: [overtaken]
base:
  agent: {position: [0, 0], heading: 0, speed: 9.26, destination: [0, 7500]}
  vessels:
    - {name: faster ship astern, position: [0, -1500], heading: 0, speed: 12.0}
  max_steps: 1900
variants:
  - {ships: [0], speed: [12.0, 13.5]}
  - {ships: [0], advance: [-200, 200]}
  - {ships: [0], lateral: [-60, 60]}
  - {ships: [0], turn: [-2, 2]}
  - {rotate: [0, 360]}
require: {dcpa_below: 300}
