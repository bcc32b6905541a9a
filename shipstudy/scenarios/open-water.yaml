# Scenario family (format: shipstudy/evaluation/families.py). Local frame: metres, x east, y north;
# headings in degrees clockwise from north; speeds in m/s.
family: open-water
description: >-
  Reach a destination 4 km away in open water, starting on a heading up to 120 deg off the
  destination's bearing (the nominal scenario: 90 deg off, destination on the port beam); no
  other ships.
thesis: "§5.3.1, fig. 5.5 (a): reaching the destination"
expect: []
base:
  agent: {position: [0, 0], heading: 90, speed: 9.26, destination: [0, 4000]}
  vessels: []
  max_steps: 1200
variants:
  - {ships: [agent], turn: [-210, 30]}    # heading 240 ... 120: destination angle -120 ... 120 deg
  - {rotate: [0, 360]}                    # any compass direction
