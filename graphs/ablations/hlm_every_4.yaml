# HLM-rate ablation: FeudalNav with the memory proxy map updated every 4 ticks (k = 4;
# feudalnav.yaml is k = 2).
extends: ../feudalnav.yaml
name: hlm_every_4
actors:
  hlm: {type: MemoryProxyMap, clock: {every: 4}, params: {encoder: models/hlm-encoder.pt, alpha: 0.25, map_width: 96, map_height: 72}}
