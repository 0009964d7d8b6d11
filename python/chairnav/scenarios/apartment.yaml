# An indoor scenario at 0.1 m resolution where the chair's footprint and the c-space inflation
# matter: a 12 m x 9 m apartment with a living room (left), a kitchen (lower right) and a bedroom
# (upper right), 0.9 m doors, furniture on the map, and two things the map does not have (a chair
# left near the kitchen route and a laundry basket in the bedroom). The goal is a named place.
name: apartment
description: "Apartment: 3 rooms, 0.9 m doors, named places, two unknown obstacles"
world:
  bounds: [[0.0, 12.0], [0.0, 9.0]]
  resolution: 0.1
obstacles:
  # Outer walls (0.1 m thick, inside the bounds).
  - {type: box, center: [6.0, 0.05], size: [12.0, 0.1]}
  - {type: box, center: [6.0, 8.95], size: [12.0, 0.1]}
  - {type: box, center: [0.05, 4.5], size: [0.1, 9.0]}
  - {type: box, center: [11.95, 4.5], size: [0.1, 9.0]}
  # Wall at x = 5 between the living room and the right-hand rooms, doors at y 2.0-2.9 and 6.0-6.9.
  - {type: box, center: [5.0, 1.0], size: [0.1, 2.0]}
  - {type: box, center: [5.0, 4.45], size: [0.1, 3.1]}
  - {type: box, center: [5.0, 7.95], size: [0.1, 2.1]}
  # Wall at y = 4.5 between the kitchen and the bedroom, door at x 8.0-8.9.
  - {type: box, center: [6.5, 4.5], size: [3.0, 0.1]}
  - {type: box, center: [10.45, 4.5], size: [3.1, 0.1]}
  # Furniture on the map.
  - {type: box, center: [2.5, 6.6], size: [1.6, 0.9]}       # dinner table
  - {type: box, center: [0.5, 4.0], size: [0.8, 2.0]}       # sofa
  - {type: box, center: [8.5, 0.4], size: [5.0, 0.6]}       # kitchen counter with the sink
  - {type: box, center: [11.0, 1.5], size: [1.0, 2.0]}      # fridge and cupboard
  - {type: box, center: [10.5, 7.6], size: [2.0, 1.8]}      # bed
  - {type: circle, center: [3.5, 1.2], radius: 0.35}        # armchair
  # Not on the map.
  - {type: circle, center: [6.8, 2.5], radius: 0.3, known: false}                # a chair left out
  - {type: box, center: [7.0, 6.0], size: [0.5, 0.5], angle: 0.4, known: false}  # laundry basket
# Places are where the axle centre stops; the chair's front reaches 0.85 m ahead of it.
places:
  living room: [1.5, 1.5]
  dinner table: [2.5, 5.0]
  kitchen: [8.0, 2.2]
  sink: [9.5, 1.8]
  bed: [8.3, 7.4]
start: {x: 1.5, y: 1.5, theta: 0.0}
goal: kitchen
