-- Version 5: what a label cost the annotator (docs/label-store.md, docs/method.md "Cost in
-- annotator time"): next to seconds_spent, the distinct policy timesteps that were on screen
-- while the trajectory was open. Labels made before this version keep 0 (not measured).
ALTER TABLE annotations ADD COLUMN timesteps_watched INTEGER NOT NULL DEFAULT 0;
