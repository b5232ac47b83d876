# A small lockstep graph of the framework's example actors: a seeded counter
# feeding two accumulators on different clocks, with a delayed feedback loop.
name: counter_chain
mode: lockstep
max_ticks: 50
actors:
  source: {type: Counter, params: {step: 1, jitter: 0.5}}
  fast:   {type: Accumulator, clock: {every: 1}}
  slow:   {type: Accumulator, clock: {every: 5}, params: {end_at: 40}}
connect:
  - source.count -> [fast.value, slow.value]
  - {from: slow.sum, to: source.feedback, delay: 1}
