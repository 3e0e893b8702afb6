-- Version 3: team mode. Work assignment by leases (claims) and the share of trajectories that
-- two annotators label on purpose, for inter-annotator agreement (see docs/label-store.md).
ALTER TABLE datasets ADD COLUMN agreement_fraction {{REAL}} NOT NULL DEFAULT 0.1;
-- One live lease per trajectory and annotator; a lease past expires_at is free for anyone.
-- Times are ISO 8601 UTC text, so comparing them as text orders them in time.
CREATE TABLE claims (
    trajectory_id INTEGER NOT NULL REFERENCES trajectories(id) ON DELETE CASCADE,
    annotator TEXT NOT NULL,
    claimed_at TEXT NOT NULL,
    expires_at TEXT NOT NULL,
    PRIMARY KEY (trajectory_id, annotator)
);
CREATE INDEX claims_by_expiry ON claims(expires_at);
