#!/usr/bin/env python3
"""Helpers of the synthesis flows (scripts/synth_*.sh).

  synth_report.py result DIR FAMILY STAT_JSON [PNR_LOG]   write DIR/result.txt (key=value)
  synth_report.py table RESULTS_DIR [CYCLES_TXT]           print the table of every result.txt

Resource counts come from Yosys `stat -json` after technology mapping; fmax and the critical
path from nextpnr's log: its delay (logic + routing), and the modules its cells are in, from the
start register to the end register (a cell's hierarchical name, e.g.
u_system.u_core.u_raycaster.u_compositor.g_lane[1].x_q, walked down the instances that the RTL
of rtl/ and rtl/board/ declares, from the board top named in result.txt: top=...).
Frames/s = fmax / cycles of the engine CT frame, read from the file the benchmark writes; when
that file or the entry is missing the table says so.
"""
import json
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Yosys cell types per family: LUTs (carry cells count as the LUTs they occupy), FFs, RAMs, DSPs.
FAMILIES = {
    "ice40": {
        "lut": {"SB_LUT4": 1},
        "ff": re.compile(r"^SB_DFF"),
        "bram": {"SB_RAM40_4K": 1},
        "dsp": {"SB_MAC16": 1},
        "bram_unit": "EBR 4 Kb",
        "spram": {"SB_SPRAM256KA": 1},   # the UP5K's 256 Kb single-port RAMs, listed apart
    },
    "ecp5": {
        "lut": {"LUT4": 1, "CCU2C": 2, "TRELLIS_DPR16X4": 2},
        "ff": re.compile(r"^TRELLIS_FF$"),
        "bram": {"DP16KD": 1},
        "dsp": {"MULT18X18D": 1},
        "bram_unit": "DP16KD 18 Kb",
    },
    "xc7": {
        "lut": {"LUT1": 1, "LUT2": 1, "LUT3": 1, "LUT4": 1, "LUT5": 1, "LUT6": 1,
                "RAM32M": 4, "RAM64M": 4, "RAM32X1D": 2, "RAM64X1D": 2, "RAM128X1D": 4,
                "RAM32X1S": 1, "RAM64X1S": 1, "SRL16E": 1, "SRLC32E": 1},
        "ff": re.compile(r"^FD[CPRS]E$"),
        "bram": {"RAMB36E1": 1, "RAMB18E1": 0.5},
        "dsp": {"DSP48E1": 1},
        "bram_unit": "RAMB36",
    },
}


def count_cells(family, stat_json):
    with open(stat_json) as f:
        data = json.load(f)
    design = data.get("design")
    if design is None:  # per-module only: take the top (the module with the most cells)
        mods = data["modules"]
        design = max(mods.values(), key=lambda m: m.get("num_cells", 0))
    cells = design.get("num_cells_by_type", {})
    fam = FAMILIES[family]
    out = {"lut": 0.0, "ff": 0, "bram": 0.0, "dsp": 0, "spram": 0}
    for name, n in cells.items():
        out["lut"] += fam["lut"].get(name, 0) * n
        if fam["ff"].match(name):
            out["ff"] += n
        out["bram"] += fam["bram"].get(name, 0) * n
        out["dsp"] += fam["dsp"].get(name, 0) * n
        out["spram"] += fam.get("spram", {}).get(name, 0) * n
    return out


def parse_pnr(log_path):
    """fmax (MHz) of the core clock, the constraint, and the critical path text."""
    fmax = target = None
    crit = []
    clocks = {}
    if not log_path or not os.path.exists(log_path):
        return fmax, target, crit
    with open(log_path, errors="replace") as f:
        lines = f.read().splitlines()
    for line in lines:
        m = re.search(r"Max frequency for clock\s+'([^']+)':\s*([\d.]+) MHz \((PASS|FAIL) at ([\d.]+) MHz\)", line)
        if m:  # the last report (after routing) wins; the slowest clock is the one shown
            clocks[m.group(1)] = (float(m.group(2)), float(m.group(4)))
    if clocks:
        name = min(clocks, key=lambda k: clocks[k][0])
        fmax, target = clocks[name]
    # The last critical path report block of that clock (nextpnr-ice40 also reports a
    # constant net it routes as a clock, e.g. '$PACKER_GND_NET_$glb_clk').
    start = None
    for i, line in enumerate(lines):
        if "Critical path report for clock" in line and (not clocks or "'%s'" % name in line):
            start = i
    if start is not None:
        for i, line in enumerate(lines[start:]):
            if "Max frequency" in line or "Slack histogram" in line or (i and "Critical path report" in line):
                break
            if "Defined in:" in line or re.match(r"^Info:\s+/", line):
                continue  # source locations: long and not needed to read the path
            crit.append(line)
    return fmax, target, crit


def instances(text):
    """[(module type, instance name)] of the instances `type [#(...)] u_name (` in SV text."""
    text = re.sub(r"//[^\n]*", "", text)
    out = []
    for m in re.finditer(r"\b(u_\w+)\s*\(", text):
        i = m.start() - 1
        while i >= 0 and text[i].isspace():
            i -= 1
        if i >= 0 and text[i] == ")":   # a parameter list: #( ... ), skipped backwards
            depth = 0
            while i >= 0:
                if text[i] == ")":
                    depth += 1
                elif text[i] == "(":
                    depth -= 1
                    if depth == 0:
                        break
                i -= 1
            i -= 1
            while i >= 0 and text[i].isspace():
                i -= 1
            if i < 0 or text[i] != "#":
                continue
            i -= 1
            while i >= 0 and text[i].isspace():
                i -= 1
        j = i
        while j >= 0 and (text[j].isalnum() or text[j] == "_"):
            j -= 1
        if text[j + 1:i + 1]:
            out.append((text[j + 1:i + 1], m.group(1)))
    return out


def hierarchy(rtl_dirs):
    """{(parent module, instance name): child module} of every file MODULE.sv in rtl_dirs."""
    table = {}
    for d in rtl_dirs:
        if not os.path.isdir(d):
            continue
        for name in sorted(os.listdir(d)):
            if name.endswith(".sv"):
                with open(os.path.join(d, name), errors="replace") as f:
                    for typ, inst in instances(f.read()):
                        table[(name[:-3], inst)] = typ
    return table


def cell_module(cell, top, table):
    """The module holding a netlist cell, from its hierarchical name (generate blocks and the
    cell's own name are the components that name no instance)."""
    cur = top
    for comp in cell.lstrip("\\").split("."):
        child = table.get((cur, comp))
        if child is not None:
            cur = child
    return cur


def path_cells(crit):
    """Cells of a critical path report, in order: the source, then every sink."""
    cells = []
    for line in crit:
        m = re.search(r"\b(Source|Sink)\s+(\S+)", line)
        if m:
            cells.append(m.group(2).rsplit(".", 1)[0])   # drop the port
    return cells


def path_summary(crit, top, table):
    """(start module, end module, modules passed in order, delay ns, logic ns, routing ns)."""
    mods = [cell_module(c, top, table) for c in path_cells(crit)]
    seq = [m for i, m in enumerate(mods) if i == 0 or m != mods[i - 1]]
    logic = routing = None
    for line in crit:
        m = re.search(r"([\d.]+) ns logic, ([\d.]+) ns routing", line)
        if m:
            logic, routing = float(m.group(1)), float(m.group(2))
    total = logic + routing if logic is not None else None
    return (mods[0] if mods else None, mods[-1] if mods else None, seq, total, logic, routing)


def cmd_result(out_dir, family, stat_json, pnr_log=None):
    res = {}
    path = os.path.join(out_dir, "result.txt")
    if os.path.exists(path):
        res.update(read_kv(path))
    c = count_cells(family, stat_json)
    res["luts"] = str(int(round(c["lut"])))
    res["ffs"] = str(c["ff"])
    res["brams"] = ("%g" % c["bram"])
    res["bram_unit"] = FAMILIES[family]["bram_unit"]
    if c["spram"]:
        res["sprams"] = str(c["spram"])
    res["dsps"] = str(c["dsp"])
    fmax, target, crit = parse_pnr(pnr_log)
    if fmax is not None:
        res["fmax_mhz"] = "%.2f" % fmax
        res["constraint_mhz"] = "%.2f" % target
    if crit:
        with open(os.path.join(out_dir, "critical_path.txt"), "w") as f:
            f.write("\n".join(crit) + "\n")
        top = res.get("top")
        if top:
            table = hierarchy([os.path.join(ROOT, "rtl"), os.path.join(ROOT, "rtl", "board")])
            start, end, seq, total, logic, routing = path_summary(crit, top, table)
            if start:
                res["crit_from"] = start
                res["crit_to"] = end
                res["crit_modules"] = " > ".join(seq)
            if total is not None:
                res["crit_ns"] = "%.2f" % total
                res["crit_logic_ns"] = "%.2f" % logic
                res["crit_routing_ns"] = "%.2f" % routing
    write_kv(path, res)


def read_kv(path):
    out = {}
    with open(path) as f:
        for line in f:
            if "=" in line:
                k, v = line.rstrip("\n").split("=", 1)
                out[k] = v
    return out


def write_kv(path, res):
    with open(path, "w") as f:
        for k, v in res.items():
            f.write("%s=%s\n" % (k, v))


def engine_cycles(cycles_txt):
    """{(frame, P): cycles} of the engine CT frames. Accepted lines: `<frame> ... P=<p> ...
    cycles=<n>` with a frame name containing "engine" ("engine": the full core's frame,
    "engine/12": the reduced core's); also lanes=<p>; '#' starts a comment."""
    out = {}
    if not cycles_txt or not os.path.exists(cycles_txt):
        return None
    with open(cycles_txt) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if not line or "engine" not in line.split()[0]:
                continue
            kv = dict(t.split("=", 1) for t in line.split() if "=" in t)
            p = kv.get("P", kv.get("lanes"))
            n = kv.get("cycles")
            if p and n and p.isdigit() and n.isdigit():
                out[(line.split()[0], int(p))] = int(n)
    return out


def cmd_table(results_dir, cycles_txt=None):
    rows = []
    for root, _dirs, files in os.walk(results_dir):
        if "result.txt" in files:
            rows.append(read_kv(os.path.join(root, "result.txt")))
    rows.sort(key=lambda r: (r.get("order", "9"), r.get("target", ""), r.get("config", "")))
    cycles = engine_cycles(cycles_txt)
    head = ["target", "configuration", "LUTs", "FFs", "BRAMs", "DSPs", "fmax / constraint",
            "critical path (start -> end module)", "engine CT frames/s", "status"]
    table = []
    for r in rows:
        fmax = r.get("fmax_mhz")
        tgt = r.get("constraint_mhz")
        if fmax:
            timing = "%s / %s MHz" % (fmax, tgt)
        else:
            timing = r.get("timing", "not measured")
        lanes = r.get("lanes")
        frame = r.get("frame", "engine")   # the cycles entry this build renders
        key = (frame, int(lanes)) if lanes else None
        if cycles is None:
            fps = "n/a: %s absent" % (cycles_txt or "cycles file")
        elif key not in cycles:
            fps = "n/a: no %s P=%s entry" % (frame, lanes)
        elif not fmax:
            fps = "n/a: no fmax"
        else:
            fps = "%.2f" % (float(fmax) * 1e6 / cycles[key])
            if frame != "engine":
                fps += " (%s)" % frame
        brams = r.get("brams", "-")
        if "bram_unit" in r and brams != "-":
            brams = "%s x %s" % (brams, r["bram_unit"])
            if r.get("sprams"):
                brams += " + %s x SPRAM 256 Kb" % r["sprams"]
        crit = "-"
        if r.get("crit_from"):
            crit = "%s -> %s" % (r["crit_from"], r["crit_to"])
            if r.get("crit_ns"):
                crit += " (%s ns: %s logic, %s routing)" % (r["crit_ns"], r["crit_logic_ns"],
                                                          r["crit_routing_ns"])
        table.append([r.get("target", "?"), r.get("config", "?"), r.get("luts", "-"),
                      r.get("ffs", "-"), brams, r.get("dsps", "-"), timing, crit, fps,
                      r.get("status", "?")])
    widths = [max(len(str(x)) for x in col) for col in zip(head, *table)] if table else [len(h) for h in head]
    def line(cells):
        return "| " + " | ".join(str(c).ljust(w) for c, w in zip(cells, widths)) + " |"
    print(line(head))
    print("|" + "|".join("-" * (w + 2) for w in widths) + "|")
    for t in table:
        print(line(t))
    for r in rows:   # the modules each critical path passes through
        if r.get("crit_modules"):
            print("critical path, %s %s: %s" % (r.get("target", "?"), r.get("config", "?"),
                                                r["crit_modules"]))
    if not table:
        print("(no results under %s)" % results_dir)


def main(argv):
    if len(argv) >= 4 and argv[1] == "result":
        cmd_result(argv[2], argv[3], argv[4], argv[5] if len(argv) > 5 else None)
    elif len(argv) >= 3 and argv[1] == "table":
        cmd_table(argv[2], argv[3] if len(argv) > 3 else None)
    else:
        sys.stderr.write(__doc__)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
