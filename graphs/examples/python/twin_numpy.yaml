# The learning-free twin (graphs/baselines/feudal_depth_twin.yaml) with its mid-level manager
# written in Python: depth_waypoint.py beside this file, in NumPy. Same episodes, same actions as
# the C++ DepthWaypoint, bit for bit (tests/python/test_actors.py).
#   feudalnav run graphs/examples/python/twin_numpy.yaml --episodes 2
extends: ../../baselines/feudal_depth_twin.yaml
name: twin_numpy
actors:
  mlm: {type: "python:depth_waypoint.DepthWaypoint"}  # its class declares clock every 2
