key: test_routes/noon2/route01
frames: 35
finished: true
collisions: 0
off_road: 0
stops: 1
windows:
- kind: stop
  start: 306
  scored: 2
  folder: route01_0306_stop
- kind: straight
  start: 444
  scored: 9
  folder: route01_0444_straight
