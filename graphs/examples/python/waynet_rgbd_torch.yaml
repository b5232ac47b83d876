# The RGB-D ablation (graphs/ablations/waynet_rgbd.yaml) with its WayNet run by PyTorch in a Python
# actor (torch_waynet.py beside this file; Debian's python3-torch and python3-opencv):
#   feudalnav run graphs/examples/python/waynet_rgbd_torch.yaml --episodes 2
extends: ../../ablations/waynet_rgbd.yaml
name: waynet_rgbd_torch
actors:
  mlm: {type: "python:torch_waynet.TorchWayNet", clock: {every: 2}, params: {model: models/waynet-rgbd.pt}}
