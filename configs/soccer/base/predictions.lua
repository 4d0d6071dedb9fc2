-- 300 predictive demons per learning agent, beside its role demon (the Horde of the paper's
-- title): for each of the 12 roles as target policy ("if I took role k and kept it"), five
-- cumulants at five timescales, all learned off-policy by GTD(λ) from the one behaviour the
-- role demon follows, over a smaller tile coder of their own. horde_3v3.yaml and horde_5v5.yaml
-- include this file after the role demon's config.
local roles = {"FL", "FR", "EX1L", "EX1R", "ST", "EX1M", "WL", "WR", "WM", "BL", "BR", "BM"}  -- action k-1 (soccer/roles.h kChoosable)
local cumulants = {
  ball_dx = "ball_dx",               -- ball progress per decision
  goal_for = "goal_for",             -- we score
  goal_against = "goal_against",     -- they score
  striker = "became_striker",        -- the agent becomes the striker
  crowded = "crowded",               -- a teammate too close
}
local order = {"ball_dx", "goal_for", "goal_against", "striker", "crowded"}
local gammas = {0.5, 0.7, 0.8, 0.9, 0.95}

-- What the 300 demons share is in templates (overridable as a family, e.g. in
-- configs/ablations/soccer_predictions.yaml): `predictions` holds the learner and the answer,
-- `predictions_ROLE` adds the target policy of role ROLE.
local templates = {
  predictions = {
    learner = {type = "gtd", alpha = 0.002, alpha_w = 0.00002, per_feature = true, trace_cap = 2000},
    answer = {behaviour = "behaviour", features = "predictions", lambda = 0.8},
  },
}
local policies, demons = {}, {}
for k, role in ipairs(roles) do
  policies["role_" .. role] = {type = "constant_action", action = k - 1}
  templates["predictions_" .. role] = {use = "predictions", question = {target = "role_" .. role}}
  for _, c in ipairs(order) do
    for _, gamma in ipairs(gammas) do
      demons[#demons + 1] = horde.demon {
        name = c .. "@" .. gamma .. "|" .. role,
        use = "predictions_" .. role,
        question = {gamma = gamma, r = cumulants[c]},
      }
    end
  end
end

return {
  features = {
    -- 9 variables both team sizes have, each tiled on its own: 36 active tiles + bias.
    predictions = {type = "tile_coder", tilings = 4, resolution = 8, memory = 4096,
                   signals = {"hb", "bo", "hbo", "a1b", "a1bx", "a2b", "a2bx", "c1b", "c1bx"}},
  },
  policies = policies,
  templates = templates,
  demons = demons,
  run = {log = {metrics = {"prediction", "td_error", "rupee"}}},
}
