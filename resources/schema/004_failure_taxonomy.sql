-- Version 4: each database holds its own failure-mode taxonomy (docs/label-store.md
-- "Failure-mode taxonomy"). annotations.failure_mode stores a mode id; a retired mode stays
-- valid for the labels that carry it. The seed is the built-in list (failureModeNames() and
-- failureModeTitle() in core/store/annotation.cpp; tst_taxonomystore checks they agree).
CREATE TABLE failure_modes (
    id {{AUTOINCREMENT_PK}},
    mode TEXT NOT NULL UNIQUE,
    name TEXT NOT NULL,
    description TEXT NOT NULL DEFAULT '',
    display_order INTEGER NOT NULL,
    retired INTEGER NOT NULL DEFAULT 0
);
INSERT INTO failure_modes (mode, name, display_order) VALUES
    ('repeated-grasp', 'repeated ineffective actions', 1),
    ('stagnation', 'stagnation', 2),
    ('swinging', 'large-amplitude motion', 3),
    ('drop', 'missed or dropped object', 4),
    ('other', 'other', 5);
-- Append-only, like events: every taxonomy change with the mode before and after (JSON).
-- Kept apart from events because those belong to a trajectory; the taxonomy belongs to the
-- database.
CREATE TABLE mode_events (
    id {{AUTOINCREMENT_PK}},
    mode TEXT NOT NULL,
    author TEXT NOT NULL,
    kind TEXT NOT NULL,
    before_json TEXT,
    after_json TEXT,
    at TEXT NOT NULL
);
