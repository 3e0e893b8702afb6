-- Label store schema, version 1. Applied in one transaction by core/store/schemamigrator.cpp.
-- Written in the SQL both engines share; {{AUTOINCREMENT_PK}} and {{REAL}} are replaced per
-- engine by StoreBackend::dialect (core/store/storebackend.cpp).
CREATE TABLE datasets (
    id {{AUTOINCREMENT_PK}},
    fingerprint TEXT NOT NULL UNIQUE,
    path TEXT NOT NULL,
    policy TEXT NOT NULL DEFAULT '',
    registered_at TEXT NOT NULL
);
CREATE TABLE trajectories (
    id {{AUTOINCREMENT_PK}},
    dataset_id INTEGER NOT NULL REFERENCES datasets(id) ON DELETE CASCADE,
    trajectory_key TEXT NOT NULL,
    task_id INTEGER NOT NULL DEFAULT -1,
    task TEXT NOT NULL DEFAULT '',
    length INTEGER NOT NULL,
    success INTEGER,
    UNIQUE (dataset_id, trajectory_key)
);
CREATE TABLE annotations (
    id {{AUTOINCREMENT_PK}},
    trajectory_id INTEGER NOT NULL REFERENCES trajectories(id) ON DELETE CASCADE,
    annotator TEXT NOT NULL,
    outcome TEXT,
    t_dev INTEGER,
    t_rec INTEGER,
    status TEXT NOT NULL,
    note TEXT NOT NULL DEFAULT '',
    seconds_spent {{REAL}} NOT NULL DEFAULT 0,
    source TEXT NOT NULL,
    created_at TEXT NOT NULL,
    updated_at TEXT NOT NULL,
    UNIQUE (trajectory_id, annotator)
);
-- Append-only: every change with the values before and after (JSON), for undo, redo and audit.
CREATE TABLE events (
    id {{AUTOINCREMENT_PK}},
    trajectory_id INTEGER NOT NULL REFERENCES trajectories(id) ON DELETE CASCADE,
    annotator TEXT NOT NULL,
    kind TEXT NOT NULL,
    before_json TEXT,
    after_json TEXT,
    at TEXT NOT NULL,
    undone INTEGER NOT NULL DEFAULT 0,
    redoable INTEGER NOT NULL DEFAULT 1,
    reverts INTEGER REFERENCES events(id)
);
CREATE INDEX events_by_annotator ON events(annotator, id);
CREATE TABLE model_versions (
    id {{AUTOINCREMENT_PK}},
    dataset_id INTEGER REFERENCES datasets(id) ON DELETE SET NULL,
    kind TEXT NOT NULL,
    parent_id INTEGER REFERENCES model_versions(id),
    config_json TEXT NOT NULL DEFAULT '{}',
    metrics_json TEXT NOT NULL DEFAULT '{}',
    file_path TEXT NOT NULL DEFAULT '',
    created_at TEXT NOT NULL
);
CREATE TABLE rounds (
    id {{AUTOINCREMENT_PK}},
    dataset_id INTEGER NOT NULL REFERENCES datasets(id) ON DELETE CASCADE,
    strategy TEXT NOT NULL,
    budget INTEGER NOT NULL,
    model_version_id INTEGER REFERENCES model_versions(id),
    created_at TEXT NOT NULL
);
CREATE TABLE round_entries (
    round_id INTEGER NOT NULL REFERENCES rounds(id) ON DELETE CASCADE,
    rank INTEGER NOT NULL,
    trajectory_id INTEGER NOT NULL REFERENCES trajectories(id) ON DELETE CASCADE,
    uncertainty {{REAL}} NOT NULL,
    PRIMARY KEY (round_id, rank)
);
