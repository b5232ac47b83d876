# Ablation (paper, Table 2): no high-level manager, WayNet on RGB-D.
extends: ../feudalnav.yaml
name: waynet_rgbd
remove: [hlm]
set:
  mlm.model: models/waynet-rgbd.pt
  mlm.variant: rgbd
