# A real map: the TurtleBot3 world of Nav2 (ros-navigation/navigation2, nav2_bringup/maps;
# 19.2 m x 19.2 m at 0.05 m): a hexagonal arena about 5.4 m across with a 3 x 3 grid of round
# pillars 1.1 m apart, whose 0.8 m gaps are too narrow for the 1.1 m x 0.7 m chair. So a small
# robot drives here: the field test's robot of chairnav.worlds.ROBOT (as in the generated
# posts-robot worlds): 0.42 m x 0.33 m about its axle, 0.5 m/s, a 270 degree 2.5 m scanner.
# Every blocked cell of the map is a known obstacle; the two unknown obstacles are boxes the map
# lacks, on the way from the west corner to the east one: one in the gap between the west and
# the middle pillar, one between four pillars south-east of the middle. The default goal is the
# north side, which every planner reaches driving forward (seed 0); `--goal east`, past the
# boxes, is the hard one: PSO reaches it after a reverse recovery and pure pursuit stalls there.
name: tb3-sandbox
description: "TurtleBot3 world map (hexagon with 9 pillars) for a small robot: seven places, two boxes the map lacks"
map: tb3_sandbox
world:
  bounds: [[-3.0, 3.0], [-3.0, 3.0]]   # the arena (the rest of the map is blocked or unknown)
  resolution: 0.05                      # the map's own cells: the gaps are 0.8 m
chair:
  footprint: {type: rectangle, length: 0.42, width: 0.33, offset: 0.0}
  limits: {max_linear_velocity: 0.5}
sensor: {max_range: 2.5}                # the library's 270 degree field of view
# Places are where the axle centre stops; each leaves the robot at least 0.13 m from the map at
# every heading.
places:
  west: [-2.2, 0.0]
  east: [1.9, 0.0]
  north: [0.0, 2.0]
  south: [0.0, -2.0]
  north-west: [-0.9, 1.7]
  south-east: [0.9, -1.7]
  middle: [0.55, 0.55]
obstacles:
  - {type: box, center: [-0.55, 0.0], size: [0.3, 0.3], known: false}               # a box
  - {type: box, center: [0.55, -0.55], size: [0.35, 0.3], angle: 0.4, known: false}  # a crate
start: {x: -2.2, y: 0.0, theta: 0.0}
goal: north
