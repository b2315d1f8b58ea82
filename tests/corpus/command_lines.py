"""Malformed command lines of every subcommand: each exits 2 at once with a message naming the
option (or the argument) at fault, writing nothing. None of them starts a simulation."""
import os

from corpus import refused

SCENE = '[sample]\nN = 10\n[program]\nP_star = 0.01\nmax_time = 1\n[output]\ndirectory = "out"\n'


def _folder(name):
    return lambda d: os.mkdir(os.path.join(d, name))


def _file(name, text=""):
    def make(d):
        with open(os.path.join(d, name), "w") as f:
            f.write(text)
    return make


def cases(ctx):
    scene = {"scene.toml": SCENE}
    text = {"notrun.h5": "not an HDF5 file\n"}
    m = []
    # Global options and subcommands.
    for v in ["-1", "0", "x", "1.5", "", "1025", "99999999999999999999", "nan"]:
        m.append(refused(f"threads={v or 'empty'}", ["--threads", v, "run", "--check", "scene.toml"], "--threads",
                         files=scene))
    m.append(refused("threads_no_value", ["--threads"], "--threads"))
    m.append(refused("no_subcommand", [], "subcommand"))
    m.append(refused("unknown_subcommand", ["frobnicate"], "frobnicate"))
    # run
    m.append(refused("run_no_scene", ["run"], "scene"))
    m.append(refused("run_two_scenes", ["run", "scene.toml", "scene.toml"], "scene.toml", files=scene))
    m.append(refused("run_unknown_option", ["run", "scene.toml", "--frobnicate"], "--frobnicate", files=scene))
    for v in ["-1", "0", "x", "1e9", "2147483648"]:
        m.append(refused(f"run_jobs={v}", ["run", "scene.toml", "--jobs", v, "--check"], "--jobs", files=scene))
        m.append(refused(f"run_batch={v}", ["run", "scene.toml", "--batch", v, "--check"], "--batch", files=scene))
    m.append(refused("run_jobs_and_batch", ["run", "scene.toml", "--jobs", "2", "--batch", "2", "--check"], "--batch",
                     files=scene))
    m.append(refused("run_output_file", ["run", "scene.toml", "-o", "afile", "--check"], "--output", files=scene,
                     setup=_file("afile")))
    m.append(refused("run_output_file_run", ["run", "scene.toml", "-o", "afile"], "--output", files=scene,
                     setup=_file("afile")))
    m.append(refused("run_output_empty", ["run", "scene.toml", "-o", "", "--check"], "--output", files=scene))
    m.append(refused("run_output_no_value", ["run", "scene.toml", "-o"], "--output", files=scene))
    m.append(refused("run_scene_unreadable_name", ["run", "--check", "no\x01such.toml"], "scene"))
    # info, moduli, render, analyze, plot: the file and the options.
    for sub in ["info", "moduli", "render", "analyze", "plot"]:
        extra = {"render": ["-o", "x.png"], "plot": ["-o", "plots"]}.get(sub, [])
        m.append(refused(f"{sub}_missing_file", [sub, "missing.h5", *extra], "missing.h5"))
        m.append(refused(f"{sub}_folder", [sub, "afolder", *extra], "afolder", setup=_folder("afolder")))
        m.append(refused(f"{sub}_not_a_run_file", [sub, "notrun.h5", *extra], "notrun.h5", files=text))
        m.append(refused(f"{sub}_no_file", [sub, *extra], "file"))
    m.append(refused("moduli_state_x", ["moduli", "notrun.h5", "--state", "x"], "--state", files=text))
    m.append(refused("moduli_state_-1", ["moduli", "notrun.h5", "--state", "-1"], "--state", files=text))
    m.append(refused("moduli_pivot_nan", ["moduli", "notrun.h5", "--pivot-tolerance", "nan"], "--pivot-tolerance",
                     files=text))
    for opt, v in [("--width", "0"), ("--width", "1e6"), ("--state", "x"), ("--kind", "contours"),
                   ("--force-scale", "-1"), ("--force-scale", "inf"), ("--max-width", "-1"),
                   ("--magnification", "nan"), ("--samples", "0")]:
        m.append(refused(f"render{opt}={v}", ["render", "notrun.h5", "-o", "x.png", opt, v], opt, files=text))
    m.append(refused("render_all_and_state", ["render", "notrun.h5", "-o", "x.png", "--all", "--state", "1"], "--all",
                     files=text))
    m.append(refused("render_output_folder", ["render", "notrun.h5", "-o", "afolder"], "--output", files=text,
                     setup=_folder("afolder")))
    m.append(refused("render_output_no_folder", ["render", "notrun.h5", "-o", "nofolder/x.png"], "--output",
                     files=text))
    for opt, v in [("--mesh-per-a", "0"), ("--mesh-per-a", "nan"), ("--supersampling", "0"), ("--bins", "-1"),
                   ("--bootstrap", "x"), ("--bootstrap", "-5")]:
        m.append(refused(f"analyze{opt}={v}", ["analyze", "notrun.h5", opt, v], opt, files=text))
    m.append(refused("plot_output_file", ["plot", "notrun.h5", "-o", "afile"], "--output", files=text,
                     setup=_file("afile")))
    # bench: every list item, the data folder, and the sizes it has no state for.
    for opt, v in [("--sizes", "x"), ("--sizes", "1400,x"), ("--sizes", "1400,,5600"), ("--sizes", ","),
                   ("--sizes", "0"), ("--sizes", "-1400"), ("--sizes", "7"), ("--states", "C"),
                   ("--states", "A,"), ("--thread-counts", "0"), ("--thread-counts", "1,-1"),
                   ("--batch", "0"), ("--batch", "1,x"), ("--repeats", "0"), ("--steps", "0"),
                   ("--local-damping", "1"), ("--local-damping", "nan"), ("--data", "missing")]:
        m.append(refused(f"bench{opt}={v}", ["bench", opt, v], opt))
    m.append(refused("bench_data_file", ["bench", "--data", "afile"], "--data", setup=_file("afile")))
    m.append(refused("bench_data_empty_folder", ["bench", "--data", "afolder", "--sizes", "1400"], "afolder",
                     setup=_folder("afolder")))
    m.append(refused("bench_data_damaged", ["bench", "--data", "afolder", "--sizes", "1400", "--steps", "1",
                                            "--repeats", "1"], "stateA_1400.data",
                     setup=lambda d: (_folder("afolder")(d), _file("afolder/stateA_1400.data", "garbage 12 atoms\n")(d),
                                      _file("afolder/stateB_1400.data", "x\n")(d))))
    m.append(refused("bench_moduli_sizes_alone", ["bench", "--moduli-sizes", "1400"], "--moduli-sizes"))
    m.append(refused("bench_moduli_sizes_x", ["bench", "--moduli", "--moduli-sizes", "1400,x"], "--moduli-sizes"))
    m.append(refused("bench_moduli_and_render", ["bench", "--moduli", "--render"], "--render"))
    m.append(refused("bench_render_width_0", ["bench", "--render", "--render-width", "0"], "--render-width"))
    return m
