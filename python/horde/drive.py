"""Any Gymnasium-style environment as a Horde's stream: horde.drive(h, env, episodes=N).

The environment needs reset() -> obs or (obs, info) and step(action) -> (obs, reward,
terminated, truncated, info) (Gymnasium) or (obs, reward, done, info) (classic Gym, with
info["TimeLimit.truncated"] marking a time limit). Its observation, flattened, must list the
config's `environment: {type: external}` signals in order.
"""

import numpy as np


def _observation(obs):
    return np.ascontiguousarray(obs, dtype=np.float64).reshape(-1)


def drive(h, env, episodes=1, seed=None):
    """Plays `episodes` episodes of env with the actions h chooses; h learns every step.

    seed is passed to the first reset() (reset(seed=seed)). Returns one (steps, return)
    pair per episode, the return being the sum of the rewards.
    """
    results = []
    for episode in range(episodes):
        first = env.reset(seed=seed) if (seed is not None and episode == 0) else env.reset()
        obs = first[0] if isinstance(first, tuple) else first
        action = h.start(_observation(obs))
        steps, total = 0, 0.0
        while action >= 0:
            out = env.step(action)
            if len(out) == 5:
                obs, reward, terminated, truncated, _ = out
            else:
                obs, reward, done, info = out
                truncated = bool(done and info.get("TimeLimit.truncated", False))
                terminated = bool(done and not truncated)
            action = h.step(_observation(obs), reward=float(reward), terminal=bool(terminated),
                            truncated=bool(truncated) and not terminated)
            steps += 1
            total += float(reward)
        results.append((steps, total))
    return results
