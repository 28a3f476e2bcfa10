#!/usr/bin/env python3
"""The loops of C64x+ machine code as tic6x-elf-objdump -d prints it, per function: what GCC's
schedule costs per iteration, for reports/kernels_iss.md.

A loop is a backward branch (`[pred] b .Sn TARGET` with TARGET at or before the branch). Its
iteration costs the execute packets from TARGET up to the branch (one cycle each, `nop n` n
cycles) plus the branch's five delay slots (the packets after it until five cycles have issued);
its NOP cycles are the issue slots spent waiting for loads (4 delay slots), multiplies (1 or 3)
or the branch. A loop in the SPLOOP buffer (`sploop ii` / `sploopd ii`) is listed with its ii.

  c6x_loops.py --objdump TOOL OBJECT... > loops.json
"""
import argparse
import json
import re
import subprocess
import sys

FUNCTION = re.compile(r"^([0-9a-f]+) <([^>]+)>:$")
INSN = re.compile(r"^\s*([0-9a-f]+):\s+[0-9a-f]{8}\s+(\|\|\s*)?(.*)$")
BRANCH = re.compile(r"^(\[!?[ab][0-2]\]\s+)?b\s+\.S[12]\s+([0-9a-f]+)\b")
NOP = re.compile(r"^nop\s+(\d+)")
SPLOOP = re.compile(r"^(\[!?[ab][0-2]\]\s+)?sploopd?\s+(\d+)")


def packets(lines):
    """[(address, [text, ...])] in address order: a '||' line joins the packet before it."""
    out = []
    for address, parallel, text in lines:
        if parallel and out:
            out[-1][1].append(text)
        else:
            out.append((address, [text]))
    return out


def cycles_of(packet):
    for text in packet[1]:
        m = NOP.match(text)
        if m:
            return int(m.group(1)), int(m.group(1))
    return 1, 0


def loops_of(code):
    ps = packets(code)
    index = {p[0]: i for i, p in enumerate(ps)}
    loops = []
    for i, p in enumerate(ps):
        for text in p[1]:
            m = BRANCH.match(text)
            if not m:
                continue
            target = int(m.group(2), 16)
            if target > p[0] or target not in index:
                continue
            cycles = nops = instructions = 0
            for q in ps[index[target]:i + 1]:
                c, n = cycles_of(q)
                cycles += c
                nops += n
                instructions += sum(1 for t in q[1] if not NOP.match(t))
            slots, j = 0, i + 1  # the five delay slots
            while slots < 5 and j < len(ps):
                c, n = cycles_of(ps[j])
                take = min(c, 5 - slots)
                slots += take
                cycles += take
                nops += min(n, take)
                instructions += sum(1 for t in ps[j][1] if not NOP.match(t))
                j += 1
            loops.append({"head": target, "branch": p[0], "cycles_per_iteration": cycles, "nop_cycles": nops,
                          "instructions": instructions})
    sploops = [int(m.group(2)) for _, texts in ps for t in texts for m in [SPLOOP.match(t)] if m]
    return loops, sploops


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--objdump", required=True)
    ap.add_argument("objects", nargs="+")
    args = ap.parse_args()
    result = {}
    for obj in args.objects:
        text = subprocess.run([args.objdump, "-d", obj], check=True, capture_output=True, text=True).stdout
        function, code = None, []
        def flush():
            if function is not None:
                loops, sploops = loops_of(code)
                result[function] = {"object": obj, "instructions": len(code), "loops": loops, "sploop_ii": sploops}
        for line in text.splitlines():
            m = FUNCTION.match(line)
            if m:
                flush()
                function, code = m.group(2), []
                continue
            m = INSN.match(line)
            if m and function is not None:
                code.append((int(m.group(1), 16), bool(m.group(2)), m.group(3).strip()))
        flush()
    json.dump(result, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
