key: test_routes/night1/route01
frames: 21
finished: true
collisions: 0
off_road: 0
stops: 0
windows:
- kind: straight
  start: 294
  scored: 9
  folder: route01_0294_straight
