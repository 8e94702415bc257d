"""Ma & Huang's published values, from the one file that states them:
examples/reproduce/paper_values.csv (one row per study, point and quantity; the quantity's
name carries its unit, e.g. ucs_mpa, young_gpa, phi_low_deg)."""

import csv
import os
from typing import Dict, List, Optional, Tuple

from softbond import repo

PAPER_VALUES = os.path.join(repo.EXAMPLES, "reproduce", "paper_values.csv")


def paper_values(path: str = PAPER_VALUES) -> List[dict]:
    """Every row of paper_values.csv, chi and varpi as floats (None where empty)."""
    rows = []
    with open(path) as f:
        for r in csv.DictReader(f):
            r["chi"] = float(r["chi"]) if r["chi"] else None
            r["varpi"] = float(r["varpi"]) if r["varpi"] else None
            r["value"] = float(r["value"])
            rows.append(r)
    return rows


def paper_lookup(pv: List[dict], study: str, quantity: str) -> Dict[Tuple, float]:
    """{(chi, varpi): value} of one quantity of one study (a row's study field may name
    several, separated by |)."""
    return {(r["chi"], r["varpi"]): r["value"] for r in pv
            if r["quantity"] == quantity and study in r["study"].split("|")}


def paper_value(study: str, quantity: str, pv: Optional[List[dict]] = None) -> float:
    """The one value of a quantity that a study states once (e.g. Table 2's young_gpa)."""
    found = list(paper_lookup(pv if pv is not None else paper_values(), study, quantity).values())
    if len(found) != 1:
        raise KeyError("paper_values.csv: %d rows of study %s, quantity %s (expected 1)"
                       % (len(found), study, quantity))
    return found[0]
