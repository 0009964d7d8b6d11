# The paper's second simulation case (Figs. 7-9): a U-shaped obstacle, start (-6, 0) m, goal (0, 7) m.
# The paper (citing its [13]) says a pure potential field cannot reach the goal here. It gives no
# coordinates; ours (our choice) put the U's cup across the straight line from start to goal, open
# toward the start, so the attraction to the goal pulls a pure potential field into the cup.
name: paper-case2
description: "Case 2 (Figs. 7-9): U-shape, start (-6, 0), goal (0, 7)"
world:
  bounds: [[-8.5, 8.5], [-8.5, 8.5]]
  resolution: 1.0
obstacles:
  # Cup open toward the lower left: bar along y = 5 from x = -5 to 1, arms down to y = 2.
  - {type: box, center: [-2.0, 5.0], size: [6.6, 0.6], known: true}
  - {type: box, center: [-5.0, 3.5], size: [0.6, 3.6], known: true}
  - {type: box, center: [1.0, 3.5], size: [0.6, 3.6], known: true}
start: {x: -6.0, y: 0.0, theta: 0.0}
goal: [0.0, 7.0]
