#!/usr/bin/env python3
"""Real-kernel checks (ctest label `real-kernel`): the team against rcrs-server (../shared/rcrs-server).

  real_kernel_games.py game --seed N --setting fire|stock [--mode centre|decentralised] [--steps N]
      One generated paper-recipe scenario, played by the do-nothing team and by ours (100 steps unless --steps;
      with more steps ours is compared at step 100). Passes when ours ends above the do-nothing team and the
      kernel rejected none of our commands except those of agents it reports buried, and every non-buried
      brigade acted in every cycle from ignore-until on; with blockades (stock), no brigade sent a move for a
      step in which traffic3 held it inside a blockade (it cannot move there, and must see so itself).
  real_kernel_games.py split --seed N [--processes 3,3,2,S]
      Ours in one process, then split over processes started at once (brigades per process, S = the
      station), on one fire-only scenario: the same final score to the last digit and the same decision of
      every agent in every cycle (timings aside).
  real_kernel_games.py kill --seed N
      Ours alone; the kernel is killed (SIGKILL) at about step 10: every agent must exit within 2 s, non-zero.
  real_kernel_games.py ports
      The arena's port claims (no server needed): a port another process's game has claimed, or that is in
      use, is skipped; a released claim is free again.

Exit 77 (ctest: skipped) with a loud message when the server or Java is missing.
"""

from __future__ import annotations

import argparse
import importlib.machinery
import importlib.util
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(os.environ.get("RCRS_SOURCE_DIR", Path(__file__).resolve().parents[2]))
SKIP = 77


def load_arena():
    path = ROOT / "scripts" / "arena"
    loader = importlib.machinery.SourceFileLoader("arena", str(path))
    spec = importlib.util.spec_from_loader("arena", loader)
    mod = importlib.util.module_from_spec(spec)
    sys.modules["arena"] = mod  # dataclasses look their module up there
    loader.exec_module(mod)
    return mod


def require_server(arena) -> None:
    if not (arena.SERVER / "run-game").is_file():
        print(f"SKIPPED: no rcrs-server at {arena.SERVER}: the real-kernel games did not run", flush=True)
        sys.exit(SKIP)
    if shutil.which("java") is None:
        print("SKIPPED: no java (scripts/setup installs the server's packages): the real-kernel games did not run",
              flush=True)
        sys.exit(SKIP)


def make_scenario(arena, seed: int, work: Path) -> Path:
    d = work / f"paper-{seed:03d}"
    mapgen = arena.BUILD / "rcrs_map" / "rcrs-mapgen"
    gml = arena.SHARED / "rcrs-maps" / "test" / "map"
    subprocess.run([str(mapgen), "scenario", "--map", str(gml), "--recipe", "paper", "--seed", str(seed),
                    "--out", str(d)], check=True, capture_output=True)
    return d


class Args:
    """What arena.play_real reads of its command line."""

    def __init__(self, steps: int, port: int, agent_bin: str):
        self.steps = steps
        self.port = port
        self.kernel_args: list[str] = []
        self.kernel_config = None  # the stock config (arena --comms makes another)
        self.ignore_until = None
        self.agent_bin = agent_bin


def acted_every_cycle(decisions: Path, buried: set[int], first: int, last: int) -> list[str]:
    """Brigades (not buried) that have no decision record for some cycle in [first, last]."""
    seen: dict[int, set[int]] = {}
    for line in decisions.read_text().splitlines():
        d = json.loads(line)
        if d.get("role") == "brigade":
            seen.setdefault(int(d["agent"]), set()).add(int(d["cycle"]))
    missing = []
    for agent, cycles in sorted(seen.items()):
        if agent in buried:
            continue
        gaps = [c for c in range(first, last + 1) if c not in cycles]
        if gaps:
            missing.append(f"brigade {agent} has no decision in cycles {gaps[:5]}{'...' if len(gaps) > 5 else ''}")
    return missing


def buried_agents(kernel_log: Path) -> set[int]:
    out = set()
    for line in kernel_log.read_text(errors="replace").splitlines():
        m = re.search(r"Agent .*\((\d+)\) is buried", line)
        if m:
            out.add(int(m.group(1)))
    return out


def held_in_blockades(traffic_log: Path) -> set[tuple[int, int]]:
    """(agent, timestep) for every agent traffic3 held inside a blockade at the start of that timestep."""
    out = set()
    step = 0
    for line in traffic_log.read_text(errors="replace").splitlines():
        m = re.search(r"TrafficSimulator : Timestep (\d+)$", line)
        if m:
            step = int(m.group(1))
            continue
        m = re.search(r"TrafficAgent\[id:(\d+);.*\] inside blockade", line)
        if m:
            out.add((int(m.group(1)), step))
    return out


def moves_while_held(decisions: Path, held: set[tuple[int, int]]) -> list[str]:
    """Move commands of brigades traffic3 held inside a blockade in the step the move was for."""
    out = []
    for line in decisions.read_text().splitlines():
        r = json.loads(line)
        if r.get("action") == "move" and (r["agent"], r["cycle"]) in held:
            out.append(f"brigade {r['agent']} sent a move in cycle {r['cycle']} while traffic3 held it inside a "
                       f"blockade ({r.get('why')})")
    return out


def prepare(arena, a, tag: str, steps: int) -> tuple[Path, Path, Args]:
    """A work folder with the seed's scenario and a copy of the agent (a rebuild mid-game cannot touch it)."""
    work = Path(tempfile.mkdtemp(prefix=f"rk-{tag}-{a.seed}-"))
    scn = make_scenario(arena, a.seed, work)
    agent_copy = work / "rcrs-fire-agent"
    shutil.copy2(arena.BUILD / "agent" / "rcrs-fire-agent", agent_copy)
    return work, scn, Args(steps, a.port, str(agent_copy))


def cmd_game(arena, a) -> int:
    work, scn, args = prepare(arena, a, a.setting, a.steps)
    failures = []
    dummy_args = Args(100, a.port, args.agent_bin)
    if a.comms:  # both teams on that radio
        args.kernel_config = dummy_args.kernel_config = str(arena.kernel_config_with_comms(a.comms, work / "kernel-config"))
    dummy = arena.play_real(scn.name, scn, a.setting, arena.Team("dummy", "dummy"), dummy_args, work / "dummy")
    flags = ["--mode", a.mode]
    ours = arena.play_real(scn.name, scn, a.setting, arena.Team("ours", "ours", flags), args, work / "ours")
    for g in (dummy, ours):
        if not g.ok:
            failures.append(f"{g.team} game failed: {g.why} (logs in {g.log})")
    ours_100 = dict(ours.curve).get(100, ours.score)
    print(f"scenario {scn.name} ({a.setting}, {a.mode}, {a.steps} steps, radio {a.comms or 'the stock config'}): "
          f"ours {ours_100} at step 100 "
          f"(final {ours.score}), do-nothing {dummy.score}; rejected {arena.reasons_text(ours.rejected)}; "
          f"team CPU {ours.team_cpu_s} s, peak {ours.team_rss_mb} MB, think per cycle median "
          f"{ours.think_median_ms} ms, p99 {ours.think_p99_ms} ms, max {ours.think_max_ms} ms", flush=True)
    print(f"kernel: CPU {ours.kernel_cpu_s} s, peak {ours.kernel_rss_mb} MB, {ours.kernel_threads} threads with ours; "
          f"{dummy.kernel_threads} threads with the Java dummy team", flush=True)
    if not ours.kernel_cpu_s or not ours.kernel_threads or not dummy.kernel_threads:
        failures.append(f"the arena sampled no kernel process: CPU {ours.kernel_cpu_s}, threads "
                        f"{ours.kernel_threads} (ours), {dummy.kernel_threads} (dummy)")
    elif not ours.kernel_threads < dummy.kernel_threads:
        # The Java launcher opens a connection per agent, a reader and a writer thread each in the kernel; ours
        # puts the process's agents on one.
        failures.append(f"the kernel ran {ours.kernel_threads} threads for our team against "
                        f"{dummy.kernel_threads} for the Java dummy team: our agents do not share a connection")
    if a.comms:
        # The team read the chosen radio: the channel it speaks on, the kernel's count and that channel's size.
        cfg = dict(re.findall(r"^\s*([\w.]+)\s*:\s*(\S+)", (Path(args.kernel_config) / "comms" / "arena-comms.cfg")
                              .read_text(), re.M))
        said = re.search(r"radio channel (\d+) of the kernel's (\d+) \((\d+) bytes",
                         (work / "ours" / "agent.log").read_text(errors="replace"))
        if not said:
            failures.append("the team's log does not name the radio channel it speaks on")
        elif (said.group(2) != cfg.get("comms.channels.count") or
              said.group(3) != cfg.get(f"comms.channels.{said.group(1)}.bandwidth")):
            failures.append(f"the team speaks on channel {said.group(1)} of {said.group(2)} ({said.group(3)} bytes), "
                            f"not as {a.comms} has it")
    if ours.think_cpu_median_ms is None or not 0 < ours.think_cpu_median_ms <= (ours.think_median_ms or 0):
        failures.append(f"the arena read no CPU time per cycle from the team's log, or it is above the wall "
                        f"time (one thread): on CPU {ours.think_cpu_median_ms}, wall {ours.think_median_ms}")
    if ours.think_median_ms is None or not ours.think_median_ms <= ours.think_p99_ms <= ours.think_max_ms:
        failures.append(f"the arena read no think times from the team's log, or they are out of order: median "
                        f"{ours.think_median_ms}, p99 {ours.think_p99_ms}, max {ours.think_max_ms}")
    if ours_100 is None or dummy.score is None or not ours_100 > dummy.score:
        failures.append(f"ours ({ours_100}) is not above the do-nothing team ({dummy.score})")
    not_buried = {r: n for r, n in ours.rejected.items() if "buried" not in r}
    if not_buried:
        failures.append(f"rejected commands not explained by burying: {not_buried}")
    if ours.team_exit not in (0, None):
        failures.append(f"the team exited with {ours.team_exit}")
    missing = acted_every_cycle(work / "ours" / "decisions.jsonl", buried_agents(work / "ours" / "kernel.log"),
                                3, a.steps)
    failures += missing
    if a.setting == "stock":
        # A brigade standing inside a blockade cannot move (traffic3 holds it): it must see that itself.
        held = held_in_blockades(work / "ours" / "traffic.log")
        print(f"traffic3 held {len({agent for agent, _ in held})} brigades inside blockades "
              f"({len(held)} brigade-steps)", flush=True)
        failures += moves_while_held(work / "ours" / "decisions.jsonl", held)[:5]
    for f in failures:
        print("FAIL:", f, flush=True)
    if not failures:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if failures else 0


def cmd_kill(arena, a) -> int:
    work = Path(tempfile.mkdtemp(prefix=f"rk-kill-{a.seed}-"))
    scn = make_scenario(arena, a.seed, work)
    port, claim = arena.claim_port(a.port)  # held for the whole test, closed when the process exits
    log = work / "game"
    game = subprocess.Popen([str(arena.SERVER / "run-game"), "--map", str(scn), "--steps", "100", "--port",
                             str(port), "--log", str(log), "--score", arena.SCORE, "--agents", "none", "--",
                             arena.FAST, "--collapse.create-road-blockages=false",
                             "--kernel.startup.connect-time=60000"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    failures = []
    try:
        deadline = time.time() + 240
        clear = log / "sim-clear.log"  # the last simulator: the kernel then waits for agents
        while not (clear.is_file() and "success" in clear.read_text(errors="replace")):
            if time.time() > deadline or game.poll() is not None:
                print("FAIL: the kernel and its simulators did not come up", flush=True)
                return 1
            time.sleep(0.5)
        decisions = work / "decisions.jsonl"
        agent = subprocess.Popen([str(arena.BUILD / "agent" / "rcrs-fire-agent"), "-h", "127.0.0.1", "-p", str(port),
                                  "--fire-brigades", "-1", "--fire-stations", "-1", "--set", "kernel.timesteps=100",
                                  "--decision-log", str(decisions)],
                                 stdout=open(work / "agent.log", "w"), stderr=subprocess.STDOUT)
        while True:
            cycles = [json.loads(x)["cycle"] for x in decisions.read_text().splitlines()] if decisions.is_file() else []
            if cycles and max(cycles) >= 10:
                break
            if time.time() > deadline or agent.poll() is not None:
                print(f"FAIL: the game did not reach step 10 (agent exit {agent.poll()})", flush=True)
                return 1
            time.sleep(0.2)
        kernel = subprocess.run(["pgrep", "-f", f"kernel.StartKernel.*--kernel.port={port}"],
                                capture_output=True, text=True).stdout.split()
        if not kernel:
            print("FAIL: cannot find the kernel process", flush=True)
            return 1
        t_kill = time.time()
        for pid in kernel:
            os.kill(int(pid), signal.SIGKILL)
        try:
            rc = agent.wait(timeout=10)
        except subprocess.TimeoutExpired:
            agent.kill()
            print("FAIL: the team did not exit within 10 s of the kernel's death", flush=True)
            return 1
        took = time.time() - t_kill
        print(f"kernel killed at step {max(cycles)}: the team exited with {rc} after {took:.2f} s", flush=True)
        if took > 2.0:
            failures.append(f"the team took {took:.2f} s to exit (limit 2 s)")
        if rc == 0:
            failures.append("the team exited 0 although the kernel disappeared")
        text = (work / "agent.log").read_text(errors="replace")
        if "kernel" not in text.lower():
            failures.append("the team's log does not say the kernel went away")
    finally:
        try:
            os.killpg(game.pid, signal.SIGTERM)
        except ProcessLookupError:
            pass
        game.wait(timeout=30)
    for f in failures:
        print("FAIL:", f, flush=True)
    if not failures:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if failures else 0


def decisions_by_agent(path: Path) -> dict[tuple[int, int], dict]:
    out = {}
    for line in path.read_text().splitlines():
        d = json.loads(line)
        d.pop("think_ms", None)
        d.pop("plan_ms", None)
        out[(int(d["agent"]), int(d["cycle"]))] = d
    return out


def cmd_split(arena, a) -> int:
    work, scn, args = prepare(arena, a, "split", 100)
    split = [x for x in a.processes.split(",") if x]
    one = arena.play_real(scn.name, scn, "fire", arena.Team("one", "ours"), args, work / "one")
    many = arena.play_real(scn.name, scn, "fire", arena.Team("split", "ours", [], split), args, work / "split")
    failures = [f"{g.team} game failed: {g.why} (logs in {g.log})" for g in (one, many) if not g.ok]
    print(f"scenario {scn.name} (fire): one process {one.score} (CPU {one.team_cpu_s} s, peak {one.team_rss_mb} MB),"
          f" {len(split)} processes [{a.processes}] {many.score} (CPU {many.team_cpu_s} s, largest peak "
          f"{many.team_rss_mb} MB)", flush=True)
    if not failures:
        if one.score != many.score:
            failures.append(f"final scores differ: one process {one.score}, split {many.score}")
        d1 = decisions_by_agent(work / "one" / "decisions.jsonl")
        d2 = decisions_by_agent(work / "split" / "decisions.jsonl")
        differ = sorted(k for k in set(d1) | set(d2) if d1.get(k) != d2.get(k))
        print(f"decisions: {len(d1)} records in one process, {len(d2)} split, {len(differ)} differ", flush=True)
        if not d1 or differ:
            failures.append(f"{len(differ)} (agent, cycle) decisions differ, first {differ[:3]}")
    for f in failures:
        print("FAIL:", f, flush=True)
    if not failures:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if failures else 0


def cmd_ports(arena, a) -> int:
    failures = []
    import socket
    base = a.port
    # Another process claims base and holds it (as another arena's game does while its kernel starts).
    holder = subprocess.Popen([sys.executable, "-c", (
        "import importlib.machinery, importlib.util, sys, time\n"
        f"loader = importlib.machinery.SourceFileLoader('arena', {str(ROOT / 'scripts' / 'arena')!r})\n"
        "spec = importlib.util.spec_from_loader('arena', loader); m = importlib.util.module_from_spec(spec)\n"
        "sys.modules['arena'] = m; loader.exec_module(m)\n"
        f"port, claim = m.claim_port({base}); print(port, flush=True); time.sleep(60)\n")],
        stdout=subprocess.PIPE, text=True)
    try:
        held = int(holder.stdout.readline())
        if held != base:
            failures.append(f"the other process claimed {held}, not the free {base}")
        port, claim = arena.claim_port(base)
        if port == held:
            failures.append(f"port {port} was claimed twice")
        # A port in use (a listener) is skipped as well.
        with socket.socket() as s:
            s.bind(("127.0.0.1", port + 2))
            s.listen()
            second, claim2 = arena.claim_port(port)
            if second in (held, port, port + 2):
                failures.append(f"claimed {second}: held {held}, claimed {port}, listening {port + 2}")
            claim2.close()
        claim.close()
        again, claim3 = arena.claim_port(port)
        if again != port:
            failures.append(f"a released claim is not free again: got {again}, not {port}")
        claim3.close()
    finally:
        holder.kill()
        holder.wait()
    after, claim4 = arena.claim_port(base)
    if after != base:
        failures.append(f"the claim of a process that ended is not free again: got {after}, not {base}")
    claim4.close()
    for f in failures:
        print("FAIL:", f, flush=True)
    if not failures:
        print(f"port claims from {base}: held by another process skipped, in use skipped, released free again")
    return 1 if failures else 0


def cmd_mini_real(arena, a) -> int:
    """The arena's mini-against-real table: per scenario the signed difference, per team the mean absolute one;
    a scenario played on one kernel only, or a game without a score, is left out."""
    games = []
    for sc, kernel, team, score in [("s1", "real", "ours", 0.50), ("s1", "mini", "ours", 0.60),
                                    ("s2", "real", "ours", 0.90), ("s2", "mini", "ours", 0.80),
                                    ("s3", "real", "ours", 0.30),  # no mini game
                                    ("s1", "real", "dummy", 0.20), ("s1", "mini", "dummy", 0.20),
                                    ("s2", "real", "dummy", 0.40), ("s2", "mini", "dummy", None)]:
        g = arena.Game(sc, "fire", team, kernel)
        g.score = score
        games.append(g)
    text = "\n".join(arena.mini_against_real(games, ["s1", "s2", "s3"]))
    print(text)
    failures = []
    for want in ["| s1 | fire | ours | 0.500 | 0.600 | +0.100 |", "| s2 | fire | ours | 0.900 | 0.800 | -0.100 |",
                 "ours (fire): mean absolute difference **0.100** over 2 scenarios",
                 "dummy (fire): mean absolute difference **0.000** over 1 scenarios"]:
        if want not in text:
            failures.append(f"missing: {want}")
    if "| s3 |" in text:
        failures.append("a scenario without a mini game is listed")
    if arena.mini_against_real([g for g in games if g.kernel == "real"], ["s1"]):
        failures.append("a table without mini games")
    for f in failures:
        print("FAIL:", f, flush=True)
    return 1 if failures else 0


def cmd_comms_config(arena, a) -> int:
    """scripts/arena --comms: a copy of the kernel's config whose comms.cfg includes the chosen radio; an unknown
    name or a file that is no radio configuration is refused with a message that names the problem."""
    if not (arena.SERVER / "config" / "comms").is_dir():
        print(f"SKIPPED: no kernel config at {arena.SERVER / 'config'}", flush=True)
        return 77
    failures = []
    work = Path(tempfile.mkdtemp(prefix="arena-comms-"))
    try:
        dest = arena.kernel_config_with_comms("comms-04-many", work / "cfg")
        included = (dest / "comms.cfg").read_text()
        directives = [line.strip() for line in included.splitlines() if line.strip() and not line.lstrip().startswith("#")]
        if directives != ["!include comms/arena-comms.cfg"]:
            failures.append(f"comms.cfg does not include the chosen file alone: {included!r}")
        want = (arena.SERVER / "config" / "comms" / "comms-04-many.cfg").read_text()
        if (dest / "comms" / "arena-comms.cfg").read_text() != want:
            failures.append("the included file is not comms-04-many.cfg")
        if not (dest / "kernel.cfg").is_file() or not (dest / "resq-fire.cfg").is_file():
            failures.append("the rest of the kernel's config was not copied")
        own = work / "two-radios.cfg"
        own.write_text("comms.channels.count: 1\ncomms.channels.0.type: radio\ncomms.channels.0.bandwidth: 64\n")
        dest = arena.kernel_config_with_comms(str(own), work / "cfg")  # again over the first copy
        if (dest / "comms" / "arena-comms.cfg").read_text() != own.read_text():
            failures.append("a comms file given by path is not the one included")
        for bad, expect in [("comms-99-nothing", "comms-05-medium"), (str(work / "cfg" / "kernel.cfg"), "no radio")]:
            try:
                arena.kernel_config_with_comms(bad, work / "cfg2")
                failures.append(f"--comms {bad} was accepted")
            except ValueError as e:
                if expect not in str(e):
                    failures.append(f"--comms {bad}: the message does not say {expect!r}: {e}")
    finally:
        shutil.rmtree(work, ignore_errors=True)
    for f in failures:
        print("FAIL:", f, flush=True)
    if not failures:
        print("arena --comms: the chosen radio included in a copy of the kernel's config; bad names refused")
    return 1 if failures else 0


def main() -> int:
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest="cmd", required=True)
    g = sub.add_parser("game")
    g.add_argument("--seed", type=int, required=True)
    g.add_argument("--setting", choices=["fire", "stock"], required=True)
    g.add_argument("--mode", default="centre", choices=["centre", "decentralised"])
    g.add_argument("--steps", type=int, default=100)
    g.add_argument("--port", type=int, default=31000)
    g.add_argument("--comms", help="the kernel's radio (arena --comms); default the stock config's")
    sp = sub.add_parser("split")
    sp.add_argument("--seed", type=int, required=True)
    sp.add_argument("--processes", default="3,3,2,S")
    sp.add_argument("--port", type=int, default=31600)
    k = sub.add_parser("kill")
    k.add_argument("--seed", type=int, required=True)
    k.add_argument("--port", type=int, default=31500)
    pt = sub.add_parser("ports")
    pt.add_argument("--port", type=int, default=31800)
    sub.add_parser("mini-real")
    sub.add_parser("comms-config")
    a = ap.parse_args()
    arena = load_arena()
    if a.cmd == "comms-config":
        return cmd_comms_config(arena, a)
    if a.cmd == "ports":
        return cmd_ports(arena, a)
    if a.cmd == "mini-real":
        return cmd_mini_real(arena, a)
    require_server(arena)
    return {"game": cmd_game, "split": cmd_split, "kill": cmd_kill}[a.cmd](arena, a)


if __name__ == "__main__":
    sys.exit(main())
