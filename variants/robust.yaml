# The chance-constrained design: the saturation-aware optimizer rerun with every constraint met
# by a 3-sigma margin under the tolerances of robustness/default.yaml, checked by sampling (the
# variant is refused unless every constraint holds in 99 % of the check samples)
# (mrdamper.solvers.robust_design.robust_design, deterministic, cached), never typed in.
# `mrdamper robust --variant robust` checks it again through the whole model.
variant: robust
doc: the optimized design with 3-sigma margins under the default tolerances (docs/robustness.md)
generate: [robust-geometry]
