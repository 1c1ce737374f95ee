key: test_routes/noon0/route01
frames: 40
finished: true
collisions: 0
off_road: 0
stops: 0
windows:
- kind: left
  start: 124
  scored: 7
  folder: route01_0124_left
- kind: straight
  start: 157
  scored: 9
  folder: route01_0157_straight
