key: test_routes/evening0/route00
frames: 37
finished: true
collisions: 0
off_road: 0
stops: 0
windows:
- kind: obstacle
  start: 64
  scored: 4
  folder: route00_0064_obstacle
- kind: straight
  start: 75
  scored: 9
  folder: route00_0075_straight
