evening0/route00:
- kind: obstacle
  start: 64
  scored: 4
  route_index: 2
- kind: straight
  start: 75
  scored: 9
  route_index: 2
evening1/route00:
- kind: straight
  start: 225
  scored: 9
  route_index: 6
- kind: right
  start: 312
  scored: 7
  route_index: 8
evening2/route00:
- kind: straight
  start: 378
  scored: 9
  route_index: 10
- kind: stop
  start: 421
  scored: 2
  route_index: 11
evening0/route01:
- kind: left
  start: 116
  scored: 7
  route_index: 4
- kind: straight
  start: 153
  scored: 9
  route_index: 5
evening1/route01:
- kind: straight
  start: 294
  scored: 9
  route_index: 8
evening2/route01:
- kind: straight
  start: 442
  scored: 9
  route_index: 12
