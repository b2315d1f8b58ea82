"""Malformed scenes: every key pushed to the extremes, wrong types, broken files, and the
combinations whose derived scales (time step, T0, neighbor cutoff, cell, step counts) would not
be finite or sane. Each is refused by `cohdem run --check` with exit status 2 and a message that
names the key, writing nothing. A few extreme but legal scenes are run to their end.
"""
from corpus import Case, refused, runs

# The base of every scene: legal, and quick to run.
BASE = {
    "sample": {"type": '"type1"', "N": "1400", "mc_sweeps": "5"},
    "program": {"P_star": "0.01", "max_time": "1"},
    "output": {"directory": '"out"', "progress_seconds": "1e9"},
}
RUN_BASE = {
    "sample": {"type": '"type1"', "N": "10", "mc_sweeps": "5"},
    "program": {"P_star": "0.01", "max_time": "1"},
    "output": {"directory": '"out"', "progress_seconds": "1e9"},
}
COHESIONLESS = {"material": {"F0": "0"}, "sample": {"type": '"cohesionless"'}, "program": {"P_star": None, "P_over_KN": "1e-4"}}


def scene(changes=None, base=BASE):
    """TOML text of the base with `changes` ({table: {key: literal or None}}; None removes)."""
    tables = {t: dict(keys) for t, keys in base.items()}
    for table, keys in (changes or {}).items():
        for key, value in keys.items():
            tables.setdefault(table, {})
            if value is None:
                tables[table].pop(key, None)
            else:
                tables[table][key] = value
    return "".join(f"[{t}]\n" + "".join(f"{k} = {v}\n" for k, v in keys.items()) for t, keys in tables.items())


def merge(*changes):
    out = {}
    for c in changes:
        for table, keys in c.items():
            out.setdefault(table, {}).update(keys)
    return out


def check(name, text, message, **kw):
    """The scene `text` must be refused by --check naming `message`."""
    return refused(name, ["run", "--check", "scene.toml"], message, files={"scene.toml": text}, **kw)


def check_ok(name, text, **kw):
    return Case(name, ["run", "--check", "scene.toml"], files={"scene.toml": text}, expect=(0,), untouched=True, **kw)


def safe(s):
    return "".join(c if c.isalnum() or c in "._-" else "_" for c in s)


# Values that no key takes: non-finite numbers and the wrong TOML types.
NOT_A_NUMBER = {"nan": "nan", "inf": "inf", "-inf": "-inf", "string": '"1"', "array": "[1]", "bool": "true",
                "table": "{ x = 1 }", "date": "1979-05-27"}
# Key -> the literals of {0, -1, 1e308, 5e-324, huge integer} that it refuses; the others it
# takes (shown by --check; the run group below runs several of them).
NUMBERS = {
    ("material", "K_N"): ["0", "-1", "1e308", "5e-324"],
    ("material", "K_T"): ["0", "-1", "1e308", "5e-324", "9223372036854775807"],
    ("material", "K_R"): ["-1", "1e308", "5e-324"],
    ("material", "mu"): ["-1"],
    ("material", "mu_R"): ["-1", "1e308", "5e-324"],
    ("material", "e_N"): ["0", "-1", "1e308", "9223372036854775807"],
    ("material", "tangential_damping"): ["-1", "1e308", "9223372036854775807"],
    ("material", "rolling_damping"): ["-1", "1e308", "9223372036854775807"],
    ("material", "F0"): ["-1", "1e308", "5e-324", "9223372036854775807"],
    ("material", "D0"): ["0", "-1", "1e308", "5e-324", "9223372036854775807"],
    # A diameter 1e19 times d_min: a lightest disk whose time step makes the budget too many steps.
    ("grains", "d_max"): ["0", "-1", "1e308", "5e-324", ("9223372036854775807", "program.max_time")],
    ("grains", "d_min"): ["0", "-1", "1e308", "5e-324", "9223372036854775807"],
    ("grains", "mass_max"): ["0", "-1", "1e308", "5e-324"],
    ("sample", "phi"): ["0", "-1", "1e308", "9223372036854775807"],
    ("sample", "V0_over_Vstar"): ["0", "-1"],
    ("sample", "gas_V0_over_VP"): ["-1"],  # 1e308: refused with a cohesionless base only
    ("sample", "aggregation_time"): ["0", "-1"],
    ("program", "P_star"): ["-1", "1e308"],
    ("program", "max_time"): ["0", "-1", "1e308", "9223372036854775807"],
    ("numerics", "dt_fraction"): ["0", "-1", "1e308", "5e-324", "9223372036854775807"],
    ("numerics", "skin"): ["0", "-1", "1e308", "9223372036854775807"],
    ("numerics", "inertia_number"): ["0", "-1", "1e308", "9223372036854775807"],
    ("numerics", "cell_mass"): ["0", "-1", "1e308", "5e-324"],
    ("numerics", "cell_damping"): ["-1", "1e308"],
    ("numerics", "local_damping"): ["-1", "1e308", "9223372036854775807"],
    ("numerics", "local_damping_settle_time"): ["-1", "1e308"],
    ("equilibrium", "force"): ["0", "-1", "1e308"],
    ("equilibrium", "moment"): ["0", "-1", "1e308"],
    ("equilibrium", "stress"): ["0", "-1", "1e308"],
    ("equilibrium", "kinetic"): ["0", "-1", "1e308"],
    ("output", "progress_seconds"): ["-1"],
    ("analysis", "mesh_per_a"): ["0", "-1", "1e308", "9223372036854775807"],
}
EXTREMES = ["0", "-1", "1e308", "5e-324", "9223372036854775807"]
# Extremes that the base scene refuses for another key (F0 = 0 with type 1: structure() has it).
SKIP = {("material", "F0", "0")}
# Key -> the integers it refuses among {0, -1, 2^31, 2^63 - 1}.
INTEGERS = {
    ("sample", "N"): ["0", "-1", "2147483648", "9223372036854775807"],
    ("sample", "seed"): ["-1"],
    ("sample", "samples"): ["0", "-1", "2147483648", "9223372036854775807"],
    ("sample", "mc_sweeps"): ["-1", "2147483648", "9223372036854775807"],
    ("program", "steps_per_decade"): ["0", "-1", "2147483648", "9223372036854775807"],
    ("program", "decompression_steps_per_decade"): ["0", "-1", "2147483648", "9223372036854775807"],
    ("numerics", "check_every"): ["0", "-1", "2147483648", "9223372036854775807"],
    ("output", "timeseries_every"): ["0", "-1", "2147483648", "9223372036854775807"],
    ("output", "render_width"): ["0", "-1", "2147483648", "9223372036854775807"],
    ("analysis", "supersampling"): ["0", "-1", "2147483648", "9223372036854775807"],
    ("analysis", "histogram_bins"): ["0", "-1", "2147483648", "9223372036854775807"],
}
INT_EXTREMES = ["0", "-1", "2147483648", "9223372036854775807"]
BOOLEANS = [("program", "decompress"), ("program", "moduli"), ("program", "moduli_geometric"),
            ("output", "render"), ("analysis", "at_end")]
WORDS = {("sample", "type"): ['"type3"', '""', "[]", '["type1", 1]', "1"],
         ("program", "type"): ['"shear"', "1"], ("program", "on_failure"): ['"retry"', "true"],
         ("numerics", "cell_mass_unit"): ['"kg"', '""', "1"],
         ("sample", "agitation"): ['"rotation"', '""', "true"],
         ("output", "directory"): ['""', "1", '["out"]']}


_turn = [0]


def rotate(values, k):
    """k of the values, the next k at each call: every wrong type meets several keys, and the
    corpus stays quick."""
    items = list(values.items())
    out = [items[(_turn[0] + i) % len(items)] for i in range(k)]
    _turn[0] += k
    return out


def matrix():
    _turn[0] = 0
    out = []
    for (table, key), bad in NUMBERS.items():
        full = f"{table}.{key}"
        for label, lit in rotate(NOT_A_NUMBER, 1):
            out.append(check(safe(f"{full}={label}"), scene({table: {key: lit}}), full))
        named = dict(b if isinstance(b, tuple) else (b, full) for b in bad)
        for lit in EXTREMES:
            if (table, key, lit) in SKIP:
                continue
            text = scene({table: {key: lit}})
            if lit in named:
                out.append(check(safe(f"{full}={lit}"), text, named[lit]))
            else:
                out.append(check_ok(safe(f"{full}={lit}"), text))
    for (table, key), bad in INTEGERS.items():
        full = f"{table}.{key}"
        for label, lit in rotate(NOT_A_NUMBER, 1) + [("float", "10.0")]:
            out.append(check(safe(f"{full}={label}"), scene({table: {key: lit}}), full))
        for lit in INT_EXTREMES:
            text = scene({table: {key: lit}})
            if lit in bad:
                out.append(check(safe(f"{full}={lit}"), text, full))
            else:
                out.append(check_ok(safe(f"{full}={lit}"), text))
    for table, key in BOOLEANS:
        full = f"{table}.{key}"
        for label, lit in rotate({"string": '"true"', "int": "1", "array": "[true]"}, 1):
            out.append(check(safe(f"{full}={label}"), scene({table: {key: lit}}), full))
    for (table, key), lits in WORDS.items():
        full = f"{table}.{key}"
        for i, lit in enumerate(lits):
            out.append(check(safe(f"{full}={i}"), scene({table: {key: lit}}), full))
    return out


def structure():
    """Files that are no scene, unknown names, and the rules that tie keys together."""
    m = []
    m.append(check("empty_file", "", "no pressure given"))
    m.append(check("only_comment", "# nothing\n", "no pressure given"))
    m.append(check("no_program_table", scene({"program": {"P_star": None, "max_time": None}}), "no pressure given"))
    m.append(check("binary_garbage", bytes(range(256)) * 4, "TOML syntax error"))
    m.append(check("non_utf8", b'[program]\nP_star = 0.01\n[output]\ndirectory = "\xff\xfe"\n', "TOML syntax error"))
    m.append(check("nul_byte", b"[program]\nP_star = 0.01\x00\n", "TOML syntax error"))
    m.append(check("syntax_error", "[program\nP_star = 0.01\n", "line 1"))
    m.append(check("utf16", "[program]\nP_star = 0.01\n".encode("utf-16"), "utf-8"))
    m.append(check("non_utf8_comment", b"# \xff\xfe\n[program]\nP_star = 0.01\n", "utf-8"))
    m.append(check("nested_arrays", "[program]\nP_star = 0.01\n[sample]\nN = " + "[" * 100000 + "]" * 100000 + "\n",
                   "TOML syntax error"))
    m.append(check("nested_tables", "[program]\nP_star = 0.01\n[sample]\nN = " + "{a=" * 20000 + "1" + "}" * 20000 + "\n",
                   "TOML syntax error"))
    m.append(check("many_tables", "[program]\nP_star = 0.01\n" + "".join(f"[t{i}]\n" for i in range(20000)), "'t0'"))
    # Legal spellings of a scene: a byte-order mark, CRLF line ends, dotted keys, inline tables.
    m.append(check_ok("byte_order_mark", b"\xef\xbb\xbf" + scene().encode()))
    m.append(check_ok("crlf", scene().replace("\n", "\r\n")))
    m.append(check_ok("dotted_keys", 'program.P_star = 0.01\nsample.N = 10\noutput.directory = "out"\n'))
    m.append(check_ok("inline_table", 'program = { P_star = 0.01 }\noutput = { directory = "out" }\n'))
    m.append(check("duplicate_key", "[program]\nP_star = 0.01\nP_star = 0.02\n", "TOML syntax error"))
    m.append(check("duplicate_table", "[program]\nP_star = 0.01\n[program]\nmax_time = 1\n", "TOML syntax error"))
    m.append(check("number_overflow", scene({"material": {"K_N": "1e400"}}), "1e400"))
    m.append(check("integer_overflow", scene({"sample": {"N": "99999999999999999999"}}), "line"))
    m.append(check("unknown_table", scene({"materials": {"K_N": "1"}}), "materials"))
    m.append(check("unknown_key", scene({"material": {"KN": "1"}}), "material.KN"))
    m.append(check("unknown_top_key", "N = 10\n" + scene(), "'N'"))
    m.append(check("table_as_key", scene({"sample": {"N": "{ value = 10 }"}}), "sample.N"))
    m.append(check("material_not_table", "material = 1\n" + scene(), "material"))
    m.append(check("array_of_tables", "[[material]]\nK_N = 1\n" + scene(), "material"))
    m.append(check("dotted_unknown", scene({"sample": {"N.x": "1"}}), "TOML syntax error"))
    # Pressures.
    m.append(check("two_pressures", scene({"program": {"P": "1"}}), "program.P_star and program.P"))
    m.append(check("max_of_other_unit", scene({"program": {"P_max": "1"}}), "program.P_max"))
    m.append(check("max_below_start", scene({"program": {"P_star_max": "0.001"}}), "program.P_star_max"))
    m.append(check("start_0_with_top", scene({"program": {"P_star": "0", "P_star_max": "1"}}), "program.P_star"))
    m.append(check("P_over_KN_huge", scene({"program": {"P_star": None, "P_over_KN": "1e308"}}), "program.P_over_KN"))
    m.append(check("P_over_KN_max_huge", scene({"program": {"P_star": None, "P_over_KN": "1e-3", "P_over_KN_max": "1e300"}}),
                   "program.P_over_KN_max"))
    m.append(check("P_huge", scene({"program": {"P_star": None, "P": "1e301"}}), "program.P"))
    m.append(check("too_many_states", scene({"program": {"P_star": "1e-300", "P_star_max": "1e300",
                                                        "steps_per_decade": "10000"}}), "program.steps_per_decade"))
    m.append(check("cycles_outside", scene({"program": {"P_star_max": "1", "cycles": "[2]"}}), "program.cycles"))
    m.append(check("cycles_decreasing", scene({"program": {"P_star_max": "1", "cycles": "[0.5, 0.1]"}}), "program.cycles"))
    m.append(check("cycles_nan", scene({"program": {"P_star_max": "1", "cycles": "[nan]"}}), "program.cycles"))
    m.append(check("cycles_strings", scene({"program": {"P_star_max": "1", "cycles": '["0.5"]'}}), "program.cycles"))
    m.append(check("cycles_number", scene({"program": {"P_star_max": "1", "cycles": "0.5"}}), "program.cycles"))
    m.append(check("P_star_cohesionless", scene(merge(COHESIONLESS, {"program": {"P_over_KN": None, "P_star": "0.1"}})),
                   "program.P_star"))
    m.append(check("cohesionless_P_0", scene(merge(COHESIONLESS, {"program": {"P_over_KN": "0"}})), "P > 0"))
    m.append(check("cohesionless_type_with_F0", scene({"sample": {"type": '"cohesionless"'}}), "sample.type"))
    m.append(check("type1_without_F0", scene({"material": {"F0": "0"}, "program": {"P_star": None, "P": "1"}}),
                   "sample.type"))
    # Sample types: each once (a second sample of a type is sample.samples = 2).
    m.append(check("type_twice", scene({"sample": {"type": '["type1", "type1"]'}}), "sample.type"))
    m.append(check("type_twice_apart", scene({"sample": {"type": '["type1", "type2", "type1"]'}}), "sample.type"))
    m.append(check_ok("types_two", scene({"sample": {"type": '["type1", "type2"]'}})))
    # Too few disks for the neighbor cutoff, and cutoffs no cell of 1e8 disks holds.
    for n in ("2", "3", "6", "9"):
        m.append(check(f"N={n}", scene({"sample": {"N": n}}), "sample.N"))
    m.append(check_ok("N=10", scene({"sample": {"N": "10"}})))
    m.append(check("N_small_for_skin", scene({"sample": {"N": "10"}, "numerics": {"skin": "1"}}), "sample.N"))
    m.append(check("N_small_for_D0", scene({"sample": {"N": "10"}, "material": {"D0": "0.5"}}), "sample.N"))
    m.append(check("skin_1e4", scene({"numerics": {"skin": "1e4"}}), "numerics.skin"))
    m.append(check("D0_1e4", scene({"material": {"D0": "1e4"}}), "material.D0"))
    m.append(check("d_min_above_d_max", scene({"grains": {"d_min": "2"}}), "grains.d_min"))
    m.append(check("phi_above_hexagonal", scene({"sample": {"phi": "0.95"}}), "sample.phi"))
    m.append(check_ok("phi_1e-9", scene({"sample": {"phi": "1e-9"}})))
    # Derived scales: the time step, T0 and the budgets in steps.
    m.append(check("F0_1e300", scene({"material": {"F0": "1e300"}}), "material.F0"))
    m.append(check("F0_5e-324", scene({"material": {"F0": "5e-324"}}), "material.F0"))
    m.append(check("kappa_1e-3", scene({"material": {"K_N": "1e-3"}}), "material.K_N"))
    m.append(check("max_time_1e308", scene({"program": {"max_time": "1e308"}}), "program.max_time"))
    m.append(check("max_time_1e20", scene({"program": {"max_time": "1e20"}}), "program.max_time"))
    m.append(check("dt_fraction_1e-300", scene({"numerics": {"dt_fraction": "1e-300"}}), "numerics.dt_fraction"))
    m.append(check("aggregation_time_1e308", scene({"sample": {"type": '"type2"', "aggregation_time": "1e308"}}),
                   "sample.aggregation_time"))
    m.append(check("inertia_number_1e3", scene({"numerics": {"inertia_number": "1e3"}}), "numerics.inertia_number"))
    m.append(check("cohesionless_top_1", scene(merge(COHESIONLESS, {"program": {"P_over_KN": "1e-4", "P_over_KN_max": "100"}})),
                   "program.P_over_KN_max"))
    # A gas whose collisions would overlap by more than 0.1 a (at P/K_N = 1e-4: gas_V0_over_VP <= 10).
    m.append(check("cohesionless_gas_too_fast", scene(merge(COHESIONLESS, {"sample": {"gas_V0_over_VP": "11"}})),
                   "sample.gas_V0_over_VP = 11"))
    m.append(check("cohesionless_gas_1e308", scene(merge(COHESIONLESS, {"sample": {"gas_V0_over_VP": "1e308"}})),
                   "sample.gas_V0_over_VP"))
    m.append(check_ok("cohesionless_gas_9", scene(merge(COHESIONLESS, {"sample": {"gas_V0_over_VP": "9"}}))))
    m.append(check("cohesionless_start_tiny", scene(merge(COHESIONLESS, {"program": {"P_over_KN": "1e-300"}})),
                   "program.P_over_KN"))
    m.append(check("K_R_stiff", scene({"material": {"mu_R": "0.1", "K_R": "1e10"}}), "numerics.dt_fraction"))
    m.append(check("cell_mass_tiny_scale", scene({"numerics": {"cell_mass": "1e-320"}}), "numerics.cell_mass"))
    m.append(check("local_damping_1", scene({"numerics": {"local_damping": "1"}}), "numerics.local_damping"))
    m.append(check("render_width_huge", scene({"output": {"render_width": "16385"}}), "output.render_width"))
    m.append(check("render_width_16", scene({"output": {"render_width": "16"}}), "output.render_width"))
    m.append(check("seed_huge", scene({"sample": {"seed": "18446744073709551616"}}), "line"))
    return m


def files_and_paths():
    """Scene paths that are not a readable file, and output folders that cannot be written."""
    m = []
    m.append(refused("scene_missing", ["run", "--check", "missing.toml"], "missing.toml"))
    m.append(refused("scene_folder", ["run", "--check", "folder"], "folder", setup=lambda d: __import__("os").mkdir(d + "/folder")))
    m.append(refused("scene_folder_run", ["run", "folder"], "folder", setup=lambda d: __import__("os").mkdir(d + "/folder")))
    m.append(refused("scene_empty_name", ["run", "--check", ""], "scene"))
    m.append(refused("scene_endless_device", ["run", "--check", "/dev/zero"], "larger than 16 MiB"))
    m.append(refused("scene_empty_device", ["run", "--check", "/dev/null"], "no pressure given"))
    m.append(check("output_is_file", scene({"output": {"directory": '"afile"'}}), "output.directory",
                   setup=lambda d: open(d + "/afile", "w").close()))
    m.append(check("output_under_file", scene({"output": {"directory": '"afile/sub"'}}), "output.directory",
                   setup=lambda d: open(d + "/afile", "w").close()))
    m.append(check("output_name_too_long", scene({"output": {"directory": '"' + "x" * 300 + '"'}}), "output.directory"))
    return m


def refused_by_run():
    """The findings that once failed only after a run file was written: `cohdem run` itself (not
    only --check) refuses them before it writes anything."""
    m = []
    for name, changes, key in [
            ("N=3", {"sample": {"N": "3"}}, "sample.N"),
            ("skin=1e308", {"numerics": {"skin": "1e308"}}, "numerics.skin"),
            ("F0=1e300", {"material": {"F0": "1e300"}}, "material.F0"),
            ("F0=1e7", {"material": {"F0": "1e7"}}, "material.F0"),
            ("max_time=1e308", {"program": {"max_time": "1e308"}}, "program.max_time"),
            ("dt_fraction=5e-324", {"numerics": {"dt_fraction": "5e-324"}}, "numerics.dt_fraction"),
            ("K_N=1e308", {"material": {"K_N": "1e308"}}, "material.K_N"),
            ("type_twice", {"sample": {"type": '["type1", "type1"]'}}, "sample.type"),
            ("render_width=16", {"output": {"render": "true", "render_width": "16"}}, "output.render_width")]:
        m.append(refused(safe(f"run_{name}"), ["run", "scene.toml"], key, files={"scene.toml": scene(changes, RUN_BASE)}))
    return m


def run_time():
    """Legal scenes at the extremes, run with tiny budgets: each ends (0 or 3), never refused after
    writing. Grouped into few runs."""
    m = []
    def run(name, changes, timeout=60.0):
        m.append(runs(name, ["run", "scene.toml"], files={"scene.toml": scene(changes, RUN_BASE)}, timeout=timeout))
    run("smallest_N_two_types_two_samples", {"sample": {"type": '["type1", "type2"]', "samples": "2",
                                                         "aggregation_time": "2"}, "program": {"max_time": "0.5"}})
    run("extreme_material", {"material": {"mu": "1e308", "mu_R": "1e100", "K_R": "0", "e_N": "1", "D0": "1e-100",
                                          "tangential_damping": "1", "rolling_damping": "1"}})
    run("soft_sticky_material", {"material": {"mu": "0", "e_N": "5e-324", "K_N": "10", "K_T": "1e-100", "F0": "1e-3"}})
    run("tolerances_extreme", {"equilibrium": {"force": "1e200", "moment": "1e200", "stress": "1e200", "kinetic": "1e200"},
                               "numerics": {"check_every": "2147483647", "cell_damping": "1e200",
                                            "local_damping_settle_time": "1e200"}})
    run("tolerances_tiny", {"equilibrium": {"force": "5e-324", "moment": "5e-324", "stress": "5e-324", "kinetic": "5e-324"},
                            "numerics": {"check_every": "1", "local_damping": "0", "cell_mass": "1e300"},
                            "output": {"timeseries_every": "1"}, "program": {"max_time": "0.05"}})
    run("budget_tiny_program_long", {"program": {"max_time": "5e-324", "P_star_max": "1e3", "steps_per_decade": "3",
                                                 "decompress": "true", "cycles": "[1]", "on_failure": '"continue"'}})
    run("cohesionless_extreme", merge(COHESIONLESS, {"program": {"P_over_KN": "1e-9", "P_over_KN_max": "1e-2",
                                                                 "steps_per_decade": "1", "on_failure": '"continue"',
                                                                 "max_time": "0.05"},
                                                     "numerics": {"inertia_number": "1e-300"}}))
    run("si_units_pictures_analysis", {"material": {"K_N": "1e3", "F0": "1e-5", "D0": "1e-7"},
                                       "grains": {"d_max": "1e-4", "d_min": "5e-5", "mass_max": "1e-9"},
                                       "program": {"P_star": None, "P": "1e-2", "P_max": "1e-1", "max_time": "0.2",
                                                   "on_failure": '"continue"', "moduli": "true"},
                                       "output": {"render": "true", "render_width": "25"},
                                       "analysis": {"at_end": "true", "mesh_per_a": "0.01", "supersampling": "1",
                                                    "histogram_bins": "1"}}, timeout=120.0)
    run("cohesionless_P_near_K_N", merge(COHESIONLESS, {"program": {"P_over_KN": "0.1", "P_over_KN_max": "1",
                                                                    "steps_per_decade": "1", "max_time": "0.5",
                                                                    "on_failure": '"continue"'}}))
    # The preparation cannot reach phi = 0.5 with 2000 disks: refused at run time (random
    # sequential addition stalls), naming sample.phi, with no run file and no summary.
    m.append(Case("phi_0.5_stalls", ["run", "scene.toml"], files={"scene.toml": scene(
        {"sample": {"N": "2000", "phi": "0.5"}}, RUN_BASE)}, expect=(2,), message="sample.phi",
        may_create=("out", "out/.cohdem.lock"), timeout=60.0))
    run("dilute_fluid", {"sample": {"phi": "1e-9"}, "program": {"max_time": "0.1"}})
    run("P_star_0_one_relaxation", {"program": {"P_star": "0", "max_time": "0.5"}, "sample": {"mc_sweeps": "0", "seed": "9223372036854775807"}})
    return m


def paths():
    """[path]: each key at its extremes and out of place, refused naming it; extreme legal paths run."""
    m = []
    top = {"program": {"P_star_max": "1"}}
    def path(keys, name, message):
        m.append(check(f"path_{name}", scene(merge(top, {"path": keys})), message))
    path({"step": "0.1"}, "no_type", "path.type")
    for i, value in enumerate(['"triaxial"', '""', "1", "[]"]):
        path({"type": value}, safe(f"type_{i}_{value}"), "path.type")
    bad = ["nan", "inf", '"1"', "[1]", "true"]
    refused_values = {"step": ["0", "-1", "1e308", "9223372036854775807"],
                      "max": ["0", "-1", "1e308", "5e-324", "9223372036854775807"],
                      "OCR": ["0", "-1", "1e308", "5e-324", "9223372036854775807"],
                      "failure_strain": ["0", "-1", "1e308", "9223372036854775807"],
                      "eta": ["-1", "1", "1e308", "9223372036854775807"]}
    for key, values in refused_values.items():
        kind = '"proportional"' if key == "eta" else '"biaxial"'
        for i, value in enumerate(values + bad):
            path({"type": kind, key: value}, safe(f"{key}_{i}_{value}"), "path." + key)
    path({"type": '"biaxial"', "eta": "0.1"}, "eta_on_biaxial", "path.eta")
    path({"type": '"constant_p"', "directions": "[0]"}, "directions_on_constant_p", "path.directions")
    path({"type": '"probe"', "cycles": "[0.5]"}, "cycles_on_probe", "path.cycles")
    path({"type": '"probe"', "directions": "[]"}, "directions_empty", "path.directions")
    path({"type": '"probe"', "directions": "[30, 30]"}, "directions_twice", "path.directions")
    path({"type": '"probe"', "directions": "[-1]"}, "directions_negative", "path.directions")
    path({"type": '"probe"', "directions": "[nan]"}, "directions_nan", "path.directions")
    path({"type": '"biaxial"', "at": "[2]"}, "at_above_top", "path.at")
    path({"type": '"biaxial"', "at": "[0.5, 0.1]"}, "at_decreasing", "path.at")
    path({"type": '"biaxial"', "at": "[]"}, "at_empty", "path.at")
    path({"type": '"biaxial"', "OCR": "1000"}, "OCR_below_start", "path.OCR")
    path({"type": '"biaxial"', "cycles": "[5]"}, "cycles_above_max", "path.cycles")
    path({"type": '"biaxial"', "step": "1e-7"}, "too_many_states", "path.step")
    path({"type": '"biaxial"', "unknown": "1"}, "unknown_key", "path.unknown")
    m.append(check("path_not_a_table", "path = 1\n" + scene(top), "'path' must be a table"))
    m.append(check("path_from_P_star_0", scene({"program": {"P_star": "0"}, "path": {"type": '"biaxial"'}}), "[path]"))
    # Legal extremes, run with tiny budgets: each ends, failing or not.
    for name, keys in [("probe_every_direction_tiny_step", {"type": '"probe"', "step": "1e-3", "max": "3e-3",
                                                          "directions": "[0, 90, 180, 270, 359.5]",
                                                          "failure_strain": "5e-324"}),
                       ("shear_huge_stress", {"type": '"simple_shear"', "step": "1e5", "max": "2e5",
                                              "failure_strain": "1"}),
                       ("proportional_extreme_eta", {"type": '"proportional"', "eta": "-0.999", "step": "1",
                                                     "max": "1", "OCR": "1"})]:
        m.append(runs(f"run_path_{name}", ["run", "scene.toml"],
                      files={"scene.toml": scene({"path": keys, "program": {"on_failure": '"continue"'}}, RUN_BASE)},
                      timeout=60.0))
    return m


def cases(ctx):
    return matrix() + structure() + files_and_paths() + refused_by_run() + run_time() + paths()
