key: test_routes/noon0/route00
frames: 24
finished: true
collisions: 0
off_road: 0
stops: 0
