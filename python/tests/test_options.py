"""Planner's keywords are the planner option specs: names, defaults, checks, the stub."""

import ast
import math

import pytest

import laneplan
from conftest import SOURCE

SPECS = laneplan.planner_option_specs()
POSITIONAL = ["mode", "spacing", "fallback", "smooth"]


def test_the_specs_are_the_cpp_fields():
    names = [s["name"] for s in SPECS]
    assert names == ["mode", "spacing", "tie_tolerance", "widen_lanes", "reverse_mapping",
                     "cut_radius", "on_lane_tolerance", "intersection_mode", "line_of_sight",
                     "fallback", "smooth", "smooth_max_offset", "smooth_max_heading",
                     "smooth_pull", "min_turn_radius", "turn_weight", "metrics"]
    by_name = {s["name"]: s for s in SPECS}
    assert by_name["reverse_mapping"]["words"] == ["paper_rules", "projection_only"]
    assert by_name["intersection_mode"]["words"] == ["exact", "piecewise"]
    assert by_name["spacing"]["range"] == "[0.001, 100] m"
    assert by_name["fallback"]["flag"] == "--no-fallback"


@pytest.mark.parametrize("spec", SPECS, ids=[s["name"] for s in SPECS])
def test_every_spec_is_a_keyword_with_its_default(tiny, spec):
    default = laneplan.Planner(tiny)
    assert getattr(default, spec["name"]) == spec["default"]
    assert type(getattr(default, spec["name"])) is type(spec["default"])
    p = laneplan.Planner(tiny, **{spec["name"]: spec["default"]})
    assert getattr(p, spec["name"]) == spec["default"]


def outside(spec):
    """Values just outside the spec's range (or not one of its words)."""
    if spec["type"] == "enum":
        return ["no_such_word", spec["words"][0].upper()]
    if spec["type"] == "bool":
        return []
    step = 1 if spec["type"] == "integer" else 0.0
    lo, hi = spec["min"], spec["max"]
    below = lo - step if step else (lo if not spec["min_inclusive"] else math.nextafter(lo, -math.inf))
    above = hi + step if step else (hi if not spec["max_inclusive"] else math.nextafter(hi, math.inf))
    return [below, above] + ([math.nan] if spec["type"] == "number" else [])


@pytest.mark.parametrize("spec", SPECS, ids=[s["name"] for s in SPECS])
def test_out_of_range_raises_usage_error_naming_the_option(tiny, spec):
    for bad in outside(spec):
        with pytest.raises(laneplan.UsageError, match=f"planner option {spec['name']} = "):
            laneplan.Planner(tiny, **{spec["name"]: bad})
    if spec["type"] in ("number", "integer"):
        for end in (spec["min"], spec["max"]):
            inclusive = spec["min_inclusive"] if end == spec["min"] else spec["max_inclusive"]
            if inclusive:
                assert getattr(laneplan.Planner(tiny, **{spec["name"]: end}), spec["name"]) == end


def test_positional_options_unknown_keywords_and_types(tiny):
    p = laneplan.Planner(tiny, "brute_force", 0.5, False, True)
    assert (p.mode, p.spacing, p.fallback, p.smooth) == ("brute_force", 0.5, False, True)
    assert laneplan.Planner(map=tiny, spacing=2).spacing == 2.0
    with pytest.raises(TypeError, match="unexpected keyword argument 'spacingg'"):
        laneplan.Planner(tiny, spacingg=0.5)
    with pytest.raises(TypeError, match="multiple values for argument 'mode'"):
        laneplan.Planner(tiny, "hierarchy", mode="hierarchy")
    with pytest.raises(TypeError, match="at most 5 positional"):
        laneplan.Planner(tiny, "hierarchy", 0.1, True, False, 1e-5)
    with pytest.raises(TypeError, match="widen_lanes"):
        laneplan.Planner(tiny, widen_lanes=2.5)
    with pytest.raises(TypeError, match="spacing"):
        laneplan.Planner(tiny, spacing="0.1")
    with pytest.raises(TypeError, match="mode"):
        laneplan.Planner(tiny, mode=1)
    with pytest.raises(laneplan.UsageError, match="planner option widen_lanes"):
        laneplan.Planner(tiny, widen_lanes=10**30)


def test_the_stub_signature_is_the_spec_table():
    tree = ast.parse((SOURCE / "python" / "laneplan" / "__init__.pyi").read_text())
    planner = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == "Planner")
    init = next(n for n in planner.body if isinstance(n, ast.FunctionDef) and n.name == "__init__")
    args = init.args
    positional = [a.arg for a in args.args[2:]]  # after self, map
    assert positional == POSITIONAL
    defaults = dict(zip(positional, [ast.literal_eval(d) for d in args.defaults]))
    keywords = [a.arg for a in args.kwonlyargs]
    defaults.update(zip(keywords, [ast.literal_eval(d) for d in args.kw_defaults]))
    assert sorted(positional + keywords) == sorted(s["name"] for s in SPECS)
    for s in SPECS:
        assert defaults[s["name"]] == s["default"], s["name"]
    attributes = {n.target.id for n in planner.body if isinstance(n, ast.AnnAssign)}
    assert {s["name"] for s in SPECS} <= attributes
