-- Version 6 on PostgreSQL: the three team roles, enforced by the server (docs/label-store.md
-- "Roles in team mode"). Applied after 006_team_roles.sql in the same transaction, by the
-- tables' owner or a superuser holding CREATEROLE: a member of no role is refused everything.
--   annotator  reads everything; writes labels, label events and leases only under its own
--              login name (session_user, which a client cannot change); registers datasets.
--   reviewer   an annotator that may also write other annotators' labels and their events
--              (resolving conflicts and review states) and set the agreement share.
--   admin      owns the tables: the taxonomy, migrations, deleting datasets, granting roles.
-- The roles are per database (<database>_annotator, _reviewer, _admin) since PostgreSQL's roles
-- belong to the whole server and one server often holds several label databases.
CREATE FUNCTION failurespot_role(kind text) RETURNS name LANGUAGE sql STABLE
    AS $$ SELECT (current_database() || '_' || kind)::name $$;
CREATE FUNCTION failurespot_has_role(kind text) RETURNS boolean LANGUAGE sql STABLE
    AS $$ SELECT pg_has_role(session_user, failurespot_role(kind), 'MEMBER') $$;
-- Whoever ran the migration, and whoever owned the tables before, become admins; the admin
-- role may hand out the other two. Created only when missing: a database dropped and created
-- again under the same name finds its roles.
DO $$
DECLARE
    kind text;
    owner name := (SELECT r.rolname FROM pg_class c JOIN pg_roles r ON r.oid = c.relowner
                   WHERE c.oid = 'annotations'::regclass);
BEGIN
    FOREACH kind IN ARRAY ARRAY['annotator', 'reviewer', 'admin'] LOOP
        IF NOT EXISTS (SELECT 1 FROM pg_roles WHERE rolname = failurespot_role(kind)) THEN
            EXECUTE format('CREATE ROLE %I NOLOGIN', failurespot_role(kind));
        END IF;
    END LOOP;
    EXECUTE format('GRANT %I TO %I', failurespot_role('annotator'), failurespot_role('reviewer'));
    EXECUTE format('GRANT %I TO %I WITH ADMIN OPTION', failurespot_role('annotator'), failurespot_role('admin'));
    EXECUTE format('GRANT %I TO %I WITH ADMIN OPTION', failurespot_role('reviewer'), failurespot_role('admin'));
    EXECUTE format('GRANT %I TO %I WITH ADMIN OPTION', failurespot_role('admin'), session_user);
    IF owner <> session_user THEN
        EXECUTE format('GRANT %I TO %I WITH ADMIN OPTION', failurespot_role('admin'), owner);
    END IF;
END $$;
-- An existing team database keeps working: every login that held privileges on the label
-- tables directly becomes an annotator (its direct grants, which bypassed any role, go); the
-- admin then raises whom it should (failurespot-cli labels roles DB --grant USER reviewer).
DO $$
DECLARE
    tables text[] := ARRAY['datasets', 'trajectories', 'annotations', 'events', 'model_versions', 'rounds',
                           'round_entries', 'claims', 'failure_modes', 'mode_events', 'schema_version'];
    t text;
    who name;
    admin name := failurespot_role('admin');
BEGIN
    FOR who IN SELECT DISTINCT r.rolname FROM pg_class c CROSS JOIN LATERAL aclexplode(c.relacl) a
               JOIN pg_roles r ON r.oid = a.grantee
               WHERE c.relname = ANY (tables) AND c.relnamespace = current_schema()::text::regnamespace
                 AND a.grantee <> c.relowner AND r.rolcanlogin
    LOOP
        FOREACH t IN ARRAY tables LOOP
            EXECUTE format('REVOKE ALL ON %I FROM %I', t, who);
        END LOOP;
        IF NOT pg_has_role(who, admin, 'MEMBER') THEN
            EXECUTE format('GRANT %I TO %I', failurespot_role('annotator'), who);
        END IF;
    END LOOP;
    -- The admin role owns the tables, so any admin may migrate them later; an owner needs
    -- CREATE on the schema. Warnings, not errors, when the migrating login does not own it.
    EXECUTE format('GRANT USAGE, CREATE ON SCHEMA %I TO %I', current_schema(), admin);
    EXECUTE format('GRANT USAGE ON SCHEMA %I TO %I', current_schema(), failurespot_role('annotator'));
    FOREACH t IN ARRAY tables LOOP
        EXECUTE format('ALTER TABLE %I OWNER TO %I', t, admin);
        EXECUTE format('REVOKE ALL ON %I FROM PUBLIC', t);
        EXECUTE format('GRANT SELECT ON %I TO %I', t, failurespot_role('annotator'));
    END LOOP;
    -- What an annotator writes: its labels and their events (checked below), leases, the
    -- datasets it opens (path only when known: each annotator's copy lives elsewhere), the
    -- model versions and selection rounds its workbench trains. Never UPDATE or DELETE on
    -- events, nothing on the taxonomy, schema_version or a dataset's existence.
    EXECUTE format('GRANT INSERT ON datasets, trajectories, annotations, events, claims, model_versions, rounds, round_entries TO %I',
                   failurespot_role('annotator'));
    EXECUTE format('GRANT UPDATE (path) ON datasets TO %I', failurespot_role('annotator'));
    EXECUTE format('GRANT UPDATE, DELETE ON annotations, claims TO %I', failurespot_role('annotator'));
    EXECUTE format('GRANT USAGE ON ALL SEQUENCES IN SCHEMA %I TO %I', current_schema(), failurespot_role('annotator'));
    EXECUTE format('GRANT UPDATE (agreement_fraction) ON datasets TO %I', failurespot_role('reviewer'));
    EXECUTE format('ALTER DEFAULT PRIVILEGES FOR ROLE %I IN SCHEMA %I GRANT SELECT ON TABLES TO %I',
                   admin, current_schema(), failurespot_role('annotator'));
END $$;
-- Rows of annotations and claims carry an annotator: below admin (reviewer too for
-- annotations), that must be the login. An expired lease is anyone's to clear, and a reviewer
-- ends the lease of a label it resolves.
CREATE FUNCTION failurespot_check_annotator() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
    IF failurespot_has_role('admin') OR (TG_ARGV[0] = 'reviewer' AND failurespot_has_role('reviewer')) THEN
        IF TG_OP = 'DELETE' THEN
            RETURN OLD;
        END IF;
        RETURN NEW;
    END IF;
    IF TG_OP <> 'INSERT' AND OLD.annotator IS DISTINCT FROM session_user::text THEN
        -- Nested: PL/pgSQL would read OLD.expires_at of an annotations row too.
        IF TG_TABLE_NAME = 'claims' AND TG_OP = 'DELETE' THEN
            IF failurespot_has_role('reviewer')
               OR OLD.expires_at <= to_char(clock_timestamp() AT TIME ZONE 'UTC', 'YYYY-MM-DD"T"HH24:MI:SS.MS"Z"') THEN
                RETURN OLD;
            END IF;
        END IF;
        RAISE EXCEPTION USING ERRCODE = 'insufficient_privilege',
            MESSAGE = format('%s may not change the %s of annotator %s (an annotator changes only its own)',
                             session_user, TG_TABLE_NAME, OLD.annotator);
    END IF;
    IF TG_OP = 'DELETE' THEN
        RETURN OLD;
    END IF;
    IF NEW.annotator IS DISTINCT FROM session_user::text THEN
        RAISE EXCEPTION USING ERRCODE = 'insufficient_privilege',
            MESSAGE = format('%s may not write %s as annotator %s (the annotator name is the login''s)',
                             session_user, TG_TABLE_NAME, NEW.annotator);
    END IF;
    RETURN NEW;
END $$;
-- An event is written by its annotator (or a reviewer), and an undo or redo may revert only
-- an event of the same annotator: the undo state is read from the log, so a forged revert
-- would rewrite someone else's history.
CREATE FUNCTION failurespot_check_event() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
    IF failurespot_has_role('admin') THEN
        RETURN NEW;
    END IF;
    IF NEW.annotator IS DISTINCT FROM session_user::text AND NOT failurespot_has_role('reviewer') THEN
        RAISE EXCEPTION USING ERRCODE = 'insufficient_privilege',
            MESSAGE = format('%s may not write a label event as annotator %s (the annotator name is the login''s)',
                             session_user, NEW.annotator);
    END IF;
    IF NEW.reverts IS NOT NULL AND NOT EXISTS (SELECT 1 FROM events e WHERE e.id = NEW.reverts AND e.annotator = NEW.annotator) THEN
        RAISE EXCEPTION USING ERRCODE = 'insufficient_privilege',
            MESSAGE = format('%s may not revert event %s: it is not an event of annotator %s', session_user, NEW.reverts, NEW.annotator);
    END IF;
    RETURN NEW;
END $$;
CREATE TRIGGER annotations_by_their_annotator BEFORE INSERT OR UPDATE OR DELETE ON annotations
    FOR EACH ROW EXECUTE FUNCTION failurespot_check_annotator('reviewer');
CREATE TRIGGER claims_by_their_annotator BEFORE INSERT OR UPDATE OR DELETE ON claims
    FOR EACH ROW EXECUTE FUNCTION failurespot_check_annotator('admin');
CREATE TRIGGER events_by_their_annotator BEFORE INSERT ON events
    FOR EACH ROW EXECUTE FUNCTION failurespot_check_event();
-- Granting and revoking, for `failurespot-cli labels roles`: the server checks that the caller
-- may (ADMIN OPTION on the role, which admins hold). One role per login.
CREATE FUNCTION failurespot_revoke_roles(login text) RETURNS integer LANGUAGE plpgsql AS $$
DECLARE
    kind text;
    revoked integer := 0;
BEGIN
    FOREACH kind IN ARRAY ARRAY['annotator', 'reviewer', 'admin'] LOOP
        IF EXISTS (SELECT 1 FROM pg_auth_members m JOIN pg_roles g ON g.oid = m.roleid JOIN pg_roles u ON u.oid = m.member
                   WHERE g.rolname = failurespot_role(kind) AND u.rolname = login) THEN
            EXECUTE format('REVOKE %I FROM %I', failurespot_role(kind), login);
            revoked := revoked + 1;
        END IF;
    END LOOP;
    RETURN revoked;
END $$;
CREATE FUNCTION failurespot_grant_role(login text, kind text) RETURNS void LANGUAGE plpgsql AS $$
BEGIN
    IF kind IS NULL OR kind NOT IN ('annotator', 'reviewer', 'admin') THEN
        RAISE EXCEPTION USING ERRCODE = 'invalid_parameter_value',
            MESSAGE = format('unknown role %s (annotator, reviewer or admin)', kind);
    END IF;
    IF NOT EXISTS (SELECT 1 FROM pg_roles WHERE rolname = login AND rolcanlogin) THEN
        RAISE EXCEPTION USING ERRCODE = 'undefined_object',
            MESSAGE = format('no PostgreSQL login %s: create it first (createuser %s)', login, login);
    END IF;
    PERFORM failurespot_revoke_roles(login);
    IF kind = 'admin' THEN
        EXECUTE format('GRANT %I TO %I WITH ADMIN OPTION', failurespot_role(kind), login);
    ELSE
        EXECUTE format('GRANT %I TO %I', failurespot_role(kind), login);
    END IF;
END $$;
-- The functions belong to the admin role too, like the tables.
DO $$
DECLARE
    f regprocedure;
BEGIN
    FOR f IN SELECT p.oid::regprocedure FROM pg_proc p
             WHERE p.proname LIKE 'failurespot\_%' AND p.pronamespace = current_schema()::text::regnamespace LOOP
        EXECUTE format('ALTER FUNCTION %s OWNER TO %I', f, failurespot_role('admin'));
    END LOOP;
END $$;
