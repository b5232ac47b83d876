# Stacked FeudalNav (paper, Table 1): WayNet on the current and two previous RGB-D + map
# inputs (21 channels); otherwise as feudalnav.yaml.
extends: feudalnav.yaml
name: stacked_feudalnav
set:
  mlm.model: models/waynet-rgbd-mpm3.pt
  mlm.variant: rgbd_mpm3
