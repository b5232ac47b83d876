# Training ablation: FeudalNav with a WayNet trained on DART-style demonstrations
# (`feudalnav collect --action-noise 0.3`: 30 % of the clicks execute another
# cell's actions while the frame keeps the demonstrator's click), so that it has
# seen how to recover from states off the demonstrator's path: turned the wrong
# way, facing a wall. The clean-data WayNet dithers on the spot in such states
# (docs/RESULTS.md). Everything else is graphs/feudalnav.yaml.
extends: ../feudalnav.yaml
name: dart
set:
  mlm.model: models/waynet-rgbd-mpm-dart.pt
