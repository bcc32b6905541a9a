"""Episode records and evaluation results written by hand, for the report and claims tests."""

import math

from shipstudy.evaluation import stats


def fake_record(variant, ratio, compliant):
    """An episode record by hand: reached when ``ratio`` is a number, one head-on encounter."""
    reached = not math.isnan(ratio)
    enc = {"type": "head-on", "compliant": compliant, "passed": "port" if compliant else "starboard",
           "own_acted": True, "give_way_acted": True}
    return {"variant": variant, "reached": reached, "collided": not reached, "left_channel": False,
            "path_ratio": ratio, "time_to_destination_s": 600.0 if reached else math.nan,
            "min_distance_m": 500.0, "min_dcpa_m": 100.0, "rudder_changes_per_min": 2.0,
            "encounters": [enc]}


def fake_result(agent, ratios, compliant, family="head-on", vessels=1):
    records = [fake_record(i, r, c) for i, (r, c) in enumerate(zip(ratios, compliant))]
    return {"agent": agent, "family": family, "seed": 0, "vessels": vessels, "episodes": records,
            "aggregates": stats.aggregate(records)}
