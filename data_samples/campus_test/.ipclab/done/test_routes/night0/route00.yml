key: test_routes/night0/route00
frames: 37
finished: true
collisions: 0
off_road: 0
stops: 0
windows:
- kind: straight
  start: 74
  scored: 9
  folder: route00_0074_straight
- kind: obstacle
  start: 103
  scored: 4
  folder: route00_0103_obstacle
