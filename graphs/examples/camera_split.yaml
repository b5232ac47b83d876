# A camera producing 640x480 RGB-D-sized frames, consumed in another deploy
# group: run it in one process, or as two processes (`--group camera`,
# `--group consumer`) joined by DDS; the results are bit-identical.
name: camera_split
mode: lockstep
max_ticks: 30
actors:
  camera:   {type: FrameSource, params: {width: 640, height: 480, channels: 4, end_at: 25}}
  counter:  {type: Counter, params: {jitter: 1}}
  consumer: {type: FrameSink}
  sum:      {type: Accumulator, clock: {every: 3}}
connect:
  - camera.frame -> consumer.frame
  - counter.count -> sum.value
  - {from: sum.sum, to: counter.feedback, delay: 1}
deploy:
  camera: [camera, counter]
  consumer: [consumer, sum]
