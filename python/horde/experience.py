"""Recorded experience (.hxp, docs/EXPERIENCE_FORMAT.md) as numpy arrays, read and written.

A file written by write_experience() is learned offline by the replay environment
(``environment: {type: replay, file: PATH}``), so experience gathered anywhere (a Python
simulator, a robot's log) can be learned by any Horde config with the same signals.
"""

import dataclasses
import os
import struct

import numpy as np

from ._horde import ExperienceError

MAGIC = b"HORDEXP1"
VERSION = 2
FIRST, MID, LAST = 0, 1, 2  # step types


@dataclasses.dataclass
class Experience:
    """One .hxp recording: N time steps of n signals.

    step_type (N,) uint8: 0 first, 1 mid, 2 last; reward (N,) float64: of the transition into
    the step; discount (N,) float64: 0 at a terminal; observation (N, n) float64; action (N,)
    int64: the action taken at the step, -1 on last steps; behaviour_probability (N,) float64:
    π_b(A|S), NaN on last steps.
    """

    signals: list
    ranges: list  # per signal: (min, max) or None
    actions: int
    step_type: np.ndarray
    reward: np.ndarray
    discount: np.ndarray
    observation: np.ndarray
    action: np.ndarray
    behaviour_probability: np.ndarray
    version: int = VERSION

    def __len__(self):
        return len(self.step_type)

    @property
    def episodes(self):
        """Episodes that ended (last steps)."""
        return int(np.count_nonzero(self.step_type == LAST))


def _fail(path, byte, what):
    raise ExperienceError(f"{path}: byte {byte}: {what}")


def read_experience(path):
    """Reads a .hxp file; raises horde.ExperienceError "FILE: byte N: what was expected"."""
    path = os.fspath(path)
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise ExperienceError(f"{path}: cannot open the experience file ({e.strerror})") from None
    if data[:8] != MAGIC:
        _fail(path, 0, "not a Horde experience file (bad magic)")
    if len(data) < 16:
        _fail(path, 8, "truncated header")
    version, actions = struct.unpack_from("<II", data, 8)
    if version not in (1, 2):
        _fail(path, 8, f"unsupported format version {version} (this reader knows 1 and 2)")
    if actions == 0:
        _fail(path, 12, "the recording declares 0 actions")
    if len(data) < 20:
        _fail(path, 16, "truncated header")
    (count,) = struct.unpack_from("<I", data, 16)
    if count > 100000:
        _fail(path, 16, f"implausible signal count {count}")
    pos = 20
    signals = []
    for k in range(count):
        if pos + 4 > len(data):
            _fail(path, pos, f"bad length of signal name {k}")
        (length,) = struct.unpack_from("<I", data, pos)
        if length == 0 or length > 4096:
            _fail(path, pos, f"bad length of signal name {k}")
        if pos + 4 + length > len(data):
            _fail(path, pos, f"truncated signal name {k}")
        signals.append(data[pos + 4:pos + 4 + length].decode("utf-8"))
        pos += 4 + length
    ranges = [None] * count
    if version >= 2:
        for k in range(count):
            if pos >= len(data) or data[pos] > 1:
                _fail(path, pos, f"bad range flag of signal {k}")
            has = data[pos]
            pos += 1
            if has:
                if pos + 16 > len(data):
                    _fail(path, pos, f"truncated range of signal {k}")
                lo, hi = struct.unpack_from("<dd", data, pos)
                if not lo < hi:
                    _fail(path, pos, f"empty range of signal {k}")
                ranges[k] = (lo, hi)
                pos += 16
    # Records: a last step has no action and probability (12 bytes fewer).
    full = 1 + 16 + 8 * count + 12
    short = full - 12
    offsets = []
    while pos < len(data):
        t = data[pos]
        if t > 2:
            _fail(path, pos, f"unknown step type {t} (expected 0 first, 1 mid, 2 last)")
        size = short if t == LAST else full
        if pos + size > len(data):
            _fail(path, pos, "truncated record (" + ("observation" if pos + short > len(data) else "action") + ")")
        offsets.append(pos)
        pos += size
    buffer = np.frombuffer(data, dtype=np.uint8)
    at = np.asarray(offsets, dtype=np.int64)
    n = len(offsets)

    def gather(start, width):  # bytes [at + start, at + start + width) of every record
        return buffer[at[:, None] + start + np.arange(width)] if n else np.zeros((0, width), np.uint8)

    step_type = buffer[at].copy() if n else np.zeros(0, np.uint8)
    reward = gather(1, 8).copy().view("<f8").reshape(n)
    discount = gather(9, 8).copy().view("<f8").reshape(n)
    observation = gather(17, 8 * count).copy().view("<f8").reshape(n, count)
    action = np.full(n, -1, dtype=np.int64)
    probability = np.full(n, np.nan)
    acting = np.flatnonzero(step_type != LAST)
    if len(acting):
        tail = at[acting, None] + 17 + 8 * count
        action[acting] = buffer[tail + np.arange(4)].copy().view("<u4").reshape(len(acting))
        probability[acting] = buffer[tail + 4 + np.arange(8)].copy().view("<f8").reshape(len(acting))
        bad = np.flatnonzero(action[acting] >= actions)
        if len(bad):
            k = acting[bad[0]]
            _fail(path, int(at[k]) + 17 + 8 * count,
                  f"action {action[k]} out of range (the recording has {actions} actions)")
        bad = np.flatnonzero(~((probability[acting] > 0) & (probability[acting] <= 1)))
        if len(bad):
            k = acting[bad[0]]
            _fail(path, int(at[k]) + 21 + 8 * count, f"behaviour probability {probability[k]} outside (0, 1]")
    return Experience(signals, ranges, int(actions), step_type, reward, discount, observation, action, probability,
                      version)


def _check(condition, message):
    if not condition:
        raise ValueError("write_experience: " + message)


def write_experience(path, signals, actions, step_type, reward, discount, observation, action,
                     behaviour_probability, ranges=None):
    """Writes a .hxp file (format version 2) from arrays shaped as Experience's fields.

    Episodes must be well formed (first, mid..., last; a file may end mid-episode), actions in
    [0, actions) and probabilities in (0, 1] on every step that is not last (their values on
    last steps are ignored). ValueError naming the step when they are not.
    """
    signals = [str(s) for s in signals]
    n = len(signals)
    _check(n >= 1, "at least one signal is needed")
    _check(len(set(signals)) == n and all(signals), "signal names must be non-empty and distinct")
    _check(int(actions) >= 1, f"actions: expected at least 1, got {actions}")
    step_type = np.asarray(step_type, dtype=np.uint8).reshape(-1)
    count = len(step_type)
    reward = np.asarray(reward, dtype="<f8").reshape(count)
    discount = np.asarray(discount, dtype="<f8").reshape(count)
    observation = np.asarray(observation, dtype="<f8")
    _check(observation.shape == (count, n), f"observation: expected shape ({count}, {n}), got {observation.shape}")
    action = np.asarray(action, dtype=np.int64).reshape(count)
    probability = np.asarray(behaviour_probability, dtype="<f8").reshape(count)
    ranges = [None] * n if ranges is None else list(ranges)
    _check(len(ranges) == n, f"ranges: expected {n} entries (None or (min, max)), got {len(ranges)}")
    open_episode = False
    for k in range(count):
        t = int(step_type[k])
        _check(t in (FIRST, MID, LAST), f"step {k}: unknown step type {t} (expected 0 first, 1 mid, 2 last)")
        _check((t == FIRST) != open_episode, f"step {k}: " + (
            "an episode starts before the previous one ended" if t == FIRST else "expected the first step of an episode"))
        open_episode = t != LAST
        if t != LAST:
            _check(0 <= action[k] < int(actions), f"step {k}: action {action[k]} out of range [0, {actions})")
            _check(0 < probability[k] <= 1, f"step {k}: behaviour probability {probability[k]} outside (0, 1]")
    header = bytearray(MAGIC)
    header += struct.pack("<III", VERSION, int(actions), n)
    for s in signals:
        name = s.encode("utf-8")
        header += struct.pack("<I", len(name)) + name
    for r in ranges:
        if r is None:
            header += b"\x00"
        else:
            lo, hi = float(r[0]), float(r[1])
            _check(lo < hi, f"ranges: min {lo} must be below max {hi}")
            header += b"\x01" + struct.pack("<dd", lo, hi)
    with open(os.fspath(path), "wb") as f:
        f.write(header)
        for k in range(count):
            t = int(step_type[k])
            f.write(struct.pack("<Bdd", t, reward[k], discount[k]))
            f.write(observation[k].tobytes())
            if t != LAST:
                f.write(struct.pack("<Id", int(action[k]), probability[k]))
