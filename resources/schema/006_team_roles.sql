-- Version 6: team roles (docs/label-store.md "Roles in team mode"). The event log becomes
-- append-only for everyone but an admin: undo and redo no longer flag the events they revert
-- (undone, redoable) but are read from the log itself (an event is undone when the newest event
-- reverting it is an undo; redoable while its annotator saved nothing since that undo), so no
-- role needs UPDATE on events. The flags the log already holds agree with that reading, so
-- dropping them loses nothing. The roles themselves are PostgreSQL's: 006_team_roles.pgsql,
-- applied in the same transaction on a server. A SQLite file stays single-user.
CREATE INDEX events_by_reverted ON events(reverts);
ALTER TABLE events DROP COLUMN undone;
ALTER TABLE events DROP COLUMN redoable;
