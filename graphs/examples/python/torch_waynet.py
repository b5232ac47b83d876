"""WayNet in PyTorch, as a Python actor: a FeudalNav weight file (models/*.pt) run by Python's torch.

The network is the ResNet-18 of the C++ WayNet (nets/src/resnet.cpp), with the same module names,
so the file's tensors load with load_state_dict; its inputs are made as the C++ actor makes them
(OpenCV's area resize to the network's input size, RGB / 255 and depth / 10 clipped to [0, 1]) and
its heatmap's click is the same (the most likely bin, moved to the weighted mean of its 3 x 3
neighbourhood). graphs/examples/python/waynet_rgbd_torch.yaml runs it in place of the C++ WayNet of
the RGB-D ablation; tests/python/test_actors.py compares the two on the same episodes.
Single-frame variants without the map (rgb, rgbd). Needs Debian's python3-torch and python3-opencv.
"""
import cv2
import numpy as np
import torch
from torch import nn

from feudalnav.actor import Actor, Input, Output, Param
from feudalnav.weights import read_weights


class BasicBlock(nn.Module):
    def __init__(self, inputs, outputs, stride):
        super().__init__()
        self.conv1 = nn.Conv2d(inputs, outputs, 3, stride=stride, padding=1, bias=False)
        self.bn1 = nn.BatchNorm2d(outputs)
        self.conv2 = nn.Conv2d(outputs, outputs, 3, padding=1, bias=False)
        self.bn2 = nn.BatchNorm2d(outputs)
        self.downsample = None
        if stride != 1 or inputs != outputs:
            self.downsample = nn.Sequential(nn.Conv2d(inputs, outputs, 1, stride=stride, bias=False),
                                            nn.BatchNorm2d(outputs))

    def forward(self, x):
        y = torch.relu(self.bn1(self.conv1(x)))
        y = self.bn2(self.conv2(y))
        return torch.relu(y + (self.downsample(x) if self.downsample is not None else x))


class ResNet18(nn.Module):
    def __init__(self, channels, width, head):
        super().__init__()
        self.stem = nn.Conv2d(channels, width, 7, stride=2, padding=3, bias=False)
        self.stem_bn = nn.BatchNorm2d(width)
        blocks, inputs = [], width
        for stage in range(4):
            outputs = width << stage
            blocks += [BasicBlock(inputs, outputs, 1 if stage == 0 else 2), BasicBlock(outputs, outputs, 1)]
            inputs = outputs
        self.stages = nn.Sequential(*blocks)
        self.head = nn.Linear(inputs, head)

    def forward(self, x):
        y = torch.relu(self.stem_bn(self.stem(x)))
        y = torch.max_pool2d(y, 3, 2, 1)
        y = torch.nn.functional.adaptive_avg_pool2d(self.stages(y), (1, 1)).flatten(1)
        return self.head(y)


_CHANNELS = {"rgb": 3, "rgbd": 4}


def heatmap_click(probabilities, bins_x, bins_y):
    """The click as fractions of the image (float32), from a heatmap's bin probabilities."""
    row = probabilities.tolist()
    best = int(np.argmax(probabilities))  # the first maximum, as the C++ click takes
    cx, cy = best % bins_x, best // bins_x
    total = sx = sy = 0.0
    for y in range(max(0, cy - 1), min(bins_y - 1, cy + 1) + 1):
        for x in range(max(0, cx - 1), min(bins_x - 1, cx + 1) + 1):
            w = row[y * bins_x + x]
            total, sx, sy = total + w, sx + w * (x + 0.5), sy + w * (y + 0.5)
    return np.float32(sx / total / bins_x), np.float32(sy / total / bins_y)


class TorchWayNet(Actor):
    """agent (mid level, PyTorch): WayNet from a FeudalNav weight file, goal override"""

    agent = True
    clock = {"every": 2}  # t = 2 worker actions per waypoint, as graphs/feudalnav.yaml clocks WayNet
    model = Param(type=str, required=True, help="WayNet weight file (kind waynet, variant rgb or rgbd)")
    steer_confidence = Param(0.0, "also head for goal matches this confident, below beta (0 = only seen goals)",
                             range=(0, 1))

    rgb = Input("fn::Image")
    depth = Input("fn::Image", optional=True)
    goal = Input("fn::GoalMatch", optional=True)
    waypoint = Output("fn::Waypoint")

    def configure(self):
        meta, tensors = read_weights(self.model)
        if meta.get("kind") != "waynet" or meta.get("variant") not in _CHANNELS or not meta.get("bins_x"):
            raise ValueError(f"{self.model}: a heatmap WayNet of variant rgb or rgbd is needed, got "
                             f"{meta.get('kind')} {meta.get('variant')}")
        self.meta = meta
        # As the C++ nets run: one thread a pipeline, and the native convolution (oneDNN picks its
        # algorithm by batch size).
        torch.set_num_threads(1)
        torch.backends.mkldnn.enabled = False
        cv2.setNumThreads(1)
        self.net = ResNet18(_CHANNELS[meta["variant"]], meta["width"], meta["bins_x"] * meta["bins_y"])
        self.net.load_state_dict({k: torch.from_numpy(v.copy()) for k, v in tensors.items()})
        self.net.eval()

    def fire(self, ctx):
        match = self.goal.latest()
        if match is not None and match.stamp.tick == ctx.tick and match.inliers != 0 and (
                match.seen or (self.steer_confidence > 0 and match.confidence >= self.steer_confidence)):
            self.waypoint.write(x=match.aim_x if match.located else match.x,
                                y=match.aim_y if match.located else match.y, source=1)
            return
        rgb = self.rgb.latest()
        size = (self.meta["input_width"], self.meta["input_height"])
        planes = cv2.resize(rgb, size, interpolation=cv2.INTER_AREA).astype(np.float32) * (
            np.float32(1) / np.float32(255))
        planes = [planes[:, :, c] for c in range(3)]
        if self.meta["variant"] == "rgbd":
            depth = self.depth.latest()
            if depth is None:
                raise RuntimeError("this network needs depth: connect the depth input")
            d = cv2.resize(depth[:, :, 0], size, interpolation=cv2.INTER_AREA) * (np.float32(1) / np.float32(10))
            planes.append(np.clip(d, np.float32(0), np.float32(1)))
        x = torch.from_numpy(np.ascontiguousarray(np.stack(planes)[None]))
        with torch.no_grad():
            p = torch.softmax(self.net(x), 1)[0].numpy()
        fx, fy = heatmap_click(p, self.meta["bins_x"], self.meta["bins_y"])
        h, w = rgb.shape[:2]
        self.waypoint.write(x=float(fx * np.float32(w)), y=float(fy * np.float32(h)), source=0)
