# The paper's Fig. 1: the D* planned path with a U-shaped obstacle.
# The paper gives start (0, -6) m, goal (0, 7) m, a 16 m x 16 m world on 289 cells of 1 m (17 x 17,
# cell centres on integer coordinates, so the grid's outer corner is at (-8.5, -8.5)), one known
# U-shaped obstacle and two unknown ones -- but no obstacle coordinates. Ours (our choice, read off
# the figure's layout): the U opens toward the start so the straight line runs into its cup; the
# unknown obstacles sit where the initial D* path passes, so the sensor must find them and D* Lite
# must re-plan.
name: paper-fig1
description: "Fig. 1: start (0, -6), goal (0, 7), known U-shape, two unknown obstacles"
world:
  bounds: [[-8.5, 8.5], [-8.5, 8.5]]
  resolution: 1.0
obstacles:
  # Known U: bar along y = 3 from x = -3 to 3, arms at x = -3 and x = 3 down to y = -1.
  - {type: box, center: [0.0, 3.0], size: [6.6, 0.6], known: true}
  - {type: box, center: [-3.0, 1.0], size: [0.6, 4.6], known: true}
  - {type: box, center: [3.0, 1.0], size: [0.6, 4.6], known: true}
  # Unknown: a bench across the corridor left of the U, and a round table above it.
  - {type: box, center: [-5.0, 1.0], size: [3.0, 0.6], known: false}
  - {type: circle, center: [0.0, 5.2], radius: 0.7, known: false}
start: {x: 0.0, y: -6.0, theta: 1.5708}
goal: [0.0, 7.0]
