-- Version 2: annotations may carry a failure mode; queue lookups by trajectory get an index.
ALTER TABLE annotations ADD COLUMN failure_mode TEXT;
CREATE INDEX annotations_by_trajectory ON annotations(trajectory_id);
