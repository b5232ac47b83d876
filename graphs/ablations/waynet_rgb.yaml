# Ablation (paper, Table 2): no high-level manager, WayNet on RGB only.
extends: ../feudalnav.yaml
name: waynet_rgb
remove: [hlm]
disconnect: [sim.depth -> mlm.depth]
set:
  mlm.model: models/waynet-rgb.pt
  mlm.variant: rgb
