"""Robust verification: the probability that each requirement holds under stated tolerances.

A robustness study (``robustness/*.yaml``, :mod:`mrdamper.robust.document`) gives model values
distributions with units, a sampling plan and optional probability targets. The study draws the
samples (:mod:`~mrdamper.robust.sampling`, :mod:`~mrdamper.robust.distributions`), evaluates the
model on every sample through the evaluator's public ``evaluate_batch(model, samples)`` in batches
that are Dask tasks (:mod:`~mrdamper.robust.batch`, :mod:`~mrdamper.robust.executors`), and
estimates per requirement P(PASS) with a Wilson interval, quantiles of value and margin, and the
input that drives it (:mod:`~mrdamper.robust.estimators`). :mod:`~mrdamper.robust.study` joins
the steps; :mod:`mrdamper.export.robust_report` writes the reports.
"""
