"""Library-call runs over the robustness validation variants in which some pairs are
matched a second time by another matching stage, so that both columns come from one run
(``benchmarks.candidates``, ``benchmarks.repair``).

Each pair is matched by ``lscnn.api.correspond`` (the service's pipeline in this process);
where ``second(found)`` names another matching stage, the pair is matched again with the
pipeline's ``match`` replaced by it. Errors are the robustness benchmark's
(``benchmarks.robustness.score``: mean geodesic error over sqrt(area) at 1000 template
points), on its validation shapes and variants.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator, Sequence
from typing import Any

import numpy as np

from benchmarks import robustness as rb

#: ``second(found)``: the matching stage to match a pair again with, or None.
Second = Callable[[Any], Callable[..., Any] | None]
#: ``row(found, error, again, error_again)``: the fields of a pair's row besides its names
#: (``again`` is None and ``error_again`` the first error where it was not matched again).
Row = Callable[[Any, float, Any, float], dict[str, Any]]


def rematched(
    sets: Sequence[str],
    variants: Sequence[str],
    n_pairs: int,
    pipeline: Any,
    second: Second,
    row: Row,
) -> Iterator[tuple[str, str, list[dict[str, Any]], float]]:
    """``(set, variant, rows, seconds per pair)`` for every set and variant, in order."""
    import lscnn.api as api
    from lscnn.shape import Shape

    pts = rb.template_points(5000, 1000)
    for set_name in sets:
        shapes = rb.load_set(set_name, "val")
        pairs = rb.chosen_pairs(n_pairs, len(shapes))
        for variant in variants:
            rows = []
            t0 = time.perf_counter()
            for i, j in pairs:
                case = rb.make_case(set_name, variant, shapes[i], shapes[j], pts)
                src = Shape(case.source.vertices, case.source.faces)
                tgt = Shape(case.target.vertices, case.target.faces)
                found = api.correspond(src, tgt, pipeline=pipeline)
                err = rb.score(case, np.asarray(found.p2p_12))["mean_error"]
                again, err_again = None, err
                stage = second(found)
                if stage is not None:
                    first_stage = api.match
                    api.match = stage  # the pipeline's matching stage, for this pair only
                    try:
                        again = api.correspond(src, tgt, pipeline=pipeline)
                    finally:
                        api.match = first_stage
                    err_again = rb.score(case, np.asarray(again.p2p_12))["mean_error"]
                names = [shapes[i].name, shapes[j].name]
                rows.append({"pair": names, **row(found, err, again, err_again)})
            yield set_name, variant, rows, (time.perf_counter() - t0) / len(rows)
