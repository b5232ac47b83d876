# Ablation (paper, Table 2): no high-level manager, WayNet on three consecutive RGB-D inputs.
extends: ../feudalnav.yaml
name: waynet_rgbd3
remove: [hlm]
set:
  mlm.model: models/waynet-rgbd3.pt
  mlm.variant: rgbd3
