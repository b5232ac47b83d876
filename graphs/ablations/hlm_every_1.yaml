# HLM-rate ablation: FeudalNav with the memory proxy map updated every tick (k = 1;
# feudalnav.yaml is k = 2).
extends: ../feudalnav.yaml
name: hlm_every_1
actors:
  hlm: {type: MemoryProxyMap, clock: {every: 1}, params: {encoder: models/hlm-encoder.pt, alpha: 0.25, map_width: 96, map_height: 72}}
