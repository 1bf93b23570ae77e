"""Learning: `robosoccer train`, `robosoccer evaluate` and trained policies as strategies.

The only room that imports torch and Stable-Baselines3 (the optional ``[rl]`` extra:
``pip install -e ".[rl]"``); nothing else in robosoccer needs them, so the main install stays
lean and ``robosoccer play`` runs without them. `extra.require_rl` is the one check, giving the
one-line error that names the extra. The modules:

``vec_env``         in-process copies of a `robosoccer.env.SoccerEnv` as one Stable-Baselines3
                    vector env, every learning agent an entry (parameter sharing)
``policy_file``     the ``policy.zip`` format: the actor's weights and what it was trained on
``policy``          a loaded policy: observations → box actions, torch on one CPU thread
``train``           PPO on an academy scenario, with logs, checkpoints and a clean exit
``evaluate``        score rate, mean return and episode length of a policy (or random actions)
``policy_strategy`` ``policy:DIR/policy.zip``: a policy as a strategy in any match
"""
