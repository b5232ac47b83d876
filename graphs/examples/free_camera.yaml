# Free-running: a 30 Hz camera into a consumer that fires on each frame.
name: free_camera
mode: free_running
actors:
  camera:   {type: FrameSource, clock: {hz: 30}, params: {width: 640, height: 480, channels: 4}}
  consumer: {type: FrameSink, clock: {on: frame}}
connect:
  - {from: camera.frame, to: consumer.frame, depth: 2, policy: drop_oldest}
