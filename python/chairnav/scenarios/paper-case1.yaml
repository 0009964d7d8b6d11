# The paper's first simulation case (Figs. 3-6): start (-7, -6) m, goal (5, 7) m, compared with a
# potential-field motion planner at constant translational velocity. The paper shows the path but
# gives no obstacle coordinates; ours (our choice) are a few known blocks the D* path has to weave
# between, plus one unknown disc beside the route (the sensor sees it; D* need not re-plan), in the paper's 16 m x 16 m world on 1 m cells.
name: paper-case1
description: "Case 1 (Figs. 3-6): start (-7, -6), goal (5, 7), scattered obstacles"
world:
  bounds: [[-8.5, 8.5], [-8.5, 8.5]]
  resolution: 1.0
obstacles:
  - {type: box, center: [-4.0, -3.0], size: [2.6, 0.6], known: true}
  - {type: box, center: [-1.0, 0.0], size: [0.6, 4.6], known: true}
  - {type: box, center: [3.0, 2.0], size: [4.6, 0.6], known: true}
  - {type: circle, center: [-4.0, 3.0], radius: 0.8, known: true}
  - {type: polygon, vertices: [[1.6, -4.4], [3.4, -4.4], [3.4, -2.6]], known: true}
  - {type: box, center: [2.0, 5.0], size: [0.6, 2.6], known: true}
  - {type: circle, center: [5.0, 4.2], radius: 0.5, known: false}
start: {x: -7.0, y: -6.0, theta: 0.7854}
goal: [5.0, 7.0]
