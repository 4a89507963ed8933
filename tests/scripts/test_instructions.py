"""scripts/instructions.py's reading of callgrind's dumps and its shading figures, on a fixture
dump (tests/scripts/data/callgrind.frame)."""
import importlib.util

from conftest import HERE, ROOT

spec = importlib.util.spec_from_file_location("instructions", ROOT / "scripts" / "instructions.py")
instructions = importlib.util.module_from_spec(spec)
spec.loader.exec_module(instructions)


def test_object_costs_takes_exclusive_costs_by_object():
    trigger, costs = instructions.object_costs(HERE / "data" / "callgrind.frame")
    assert trigger == "Client Request: lambert"
    # the cost line after calls= is the call's inclusive cost, and is not counted
    assert costs == {"???": 700, "/usr/lib/libOSMesa.so.8": 250, "/usr/lib/libc.so.6": 5}


def test_shading_is_above_the_block_s_floor():
    rows = [{"model": m, "total": t, "jit": t // 2, "llvmpipe_c": t // 4, "other": t // 4,
             "geometry": "impostor", "uniform_switch": False}
            for m, t in (("unlit", 1000000), ("lambert", 1500000), ("on-full", 3000000))]
    blocks = instructions.shading(rows)
    assert [r["shading"] for r in rows] == [0, 500000, 2000000]
    assert rows[2]["shading_x_lambert"] == 4.0
    md = instructions.markdown(blocks).splitlines()
    assert md[0] == "### impostor"
    assert "| on-full | 3.00 | 1.50 | 0.75 | 0.75 | 2.00 | 2.00 | 4.00 | 0.33 |" in md
