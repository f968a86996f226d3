"""The batch store: an embedded SQLite database in the results directory, one row per variant.

Only the main process writes. Each finished variant (or the few a worker hands back together)
is committed in one transaction, in write-ahead-log mode: a batch killed at any moment leaves
every committed row intact and no half row, and a rerun skips the committed variants. With
``synchronous=NORMAL`` a commit survives the process being killed; after a power cut the last
few commits may be lost (SQLite, "Write-Ahead Logging"), and a rerun simply runs them again.
"""

from __future__ import annotations

import json
import math
import sqlite3
import time
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path

#: Version of the table layout.
SCHEMA_VERSION = 1
STORE_NAME = "batch.sqlite"

_SCHEMA = """
CREATE TABLE IF NOT EXISTS meta (
    key TEXT PRIMARY KEY,
    value TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS variants (
    variant INTEGER PRIMARY KEY,
    label TEXT NOT NULL DEFAULT '',
    status TEXT NOT NULL CHECK (status IN ('ok', 'failed')),
    inputs TEXT NOT NULL,
    outputs TEXT,
    error TEXT,
    seed INTEGER NOT NULL,
    started_utc TEXT,
    wall_time_s REAL,
    cpu_time_s REAL,
    worker TEXT,
    session INTEGER NOT NULL,
    attempts INTEGER NOT NULL DEFAULT 1,
    riser_cli_version TEXT,
    case_hash TEXT
);
"""


class StoreCorrupt(Exception):
    """The store file is not a readable SQLite database of a batch."""

    def __init__(self, path: Path, reason: str):
        super().__init__(f"{path}: {reason}")
        self.path = path
        self.reason = reason


class StoreMismatch(Exception):
    """The store holds another batch (its definition hash differs)."""

    def __init__(self, path: Path, old_definition: dict, new_definition: dict):
        super().__init__(f"{path} holds a different batch")
        self.path = path
        self.old_definition = old_definition
        self.new_definition = new_definition


@dataclass(frozen=True)
class Row:
    """One stored variant.

    Attributes
    ----------
    variant : int
    label : str
    status : str
        ``ok`` or ``failed``.
    inputs : dict
        Varied keys and their values.
    outputs : dict
        Kept summary values (``analyses.<analysis>.<key>``); empty for a failed variant.
    error : str or None
    seed : int
    started_utc : str
    wall_time_s, cpu_time_s : float
    worker : str
        ``host:pid`` of the process that ran it.
    session : int
        Which run of ``riser batch`` on this store produced it (1, 2, ... after resumes).
    attempts : int
        Times it was started (more than 1 when its worker process died).
    riser_cli_version, case_hash : str
        Tool version and resolved-case SHA-256 of the variant.
    """

    variant: int
    label: str
    status: str
    inputs: dict
    outputs: dict
    error: str | None
    seed: int
    started_utc: str | None
    wall_time_s: float | None
    cpu_time_s: float | None
    worker: str | None
    session: int
    attempts: int
    riser_cli_version: str | None
    case_hash: str | None


def _dumps(data) -> str:
    """JSON with NaN and infinities as null (the stored text is strict JSON)."""

    def clean(value):
        if isinstance(value, float) and not math.isfinite(value):
            return None
        if isinstance(value, dict):
            return {k: clean(v) for k, v in value.items()}
        if isinstance(value, list | tuple):
            return [clean(v) for v in value]
        return value

    return json.dumps(clean(data), allow_nan=False)


class BatchStore:
    """The SQLite store of one batch.

    Parameters
    ----------
    path : Path
        Database file (``<results>/batch.sqlite``).
    """

    def __init__(self, path: Path):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        if self.path.is_dir():
            raise StoreCorrupt(self.path, "it is a directory")
        try:
            self._db = sqlite3.connect(self.path, timeout=30.0, isolation_level=None)
        except sqlite3.Error as exc:
            raise StoreCorrupt(self.path, str(exc)) from None
        try:
            # a damaged file is found now, before anything runs, not half-way through a batch,
            # and before anything (the WAL switch, the schema) writes to it
            check = self._db.execute("PRAGMA quick_check").fetchone()
            if check is None or check[0] != "ok":
                raise StoreCorrupt(self.path, f"the database is damaged ({check and check[0]})")
            tables = {row[0] for row in self._db.execute("SELECT name FROM sqlite_master")}
            if "variants" in tables:
                columns = {row[1] for row in self._db.execute("PRAGMA table_info(variants)")}
                if not {"variant", "status", "inputs", "outputs", "session"} <= columns:
                    raise StoreCorrupt(self.path, "it holds a table of another layout")
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.execute("PRAGMA synchronous=NORMAL")
            self._db.executescript(_SCHEMA)
            self._db.execute("SELECT key, value FROM meta LIMIT 1").fetchall()
        except sqlite3.DatabaseError as exc:
            self._db.close()
            raise StoreCorrupt(self.path, str(exc)) from None
        except StoreCorrupt:
            self._db.close()
            raise
        self.session = 0

    def close(self) -> None:
        """Close the database (checkpoints the log into the main file)."""
        self._db.close()

    def __enter__(self) -> BatchStore:
        return self

    def __exit__(self, *_exc) -> None:
        self.close()

    # ----------------------------------------------------------------- definition
    def meta(self) -> dict[str, str]:
        """Every meta entry."""
        return dict(self._db.execute("SELECT key, value FROM meta").fetchall())

    def begin_session(self, definition_hash: str, definition: dict, info: dict) -> int:
        """Claim the store for this batch and start a new session; returns its number.

        Raises
        ------
        StoreMismatch
            The store was made for a batch with another definition.
        """
        meta = self.meta()
        if "definition_sha256" in meta and meta["definition_sha256"] != definition_hash:
            raise StoreMismatch(self.path, json.loads(meta.get("definition", "{}")), definition)
        session = int(meta.get("sessions", "0")) + 1
        with self._transaction():
            entries = {
                "schema_version": str(SCHEMA_VERSION),
                "definition_sha256": definition_hash,
                "definition": _dumps(definition),
                "sessions": str(session),
                **{k: str(v) for k, v in info.items()},
            }
            if "created_utc" not in meta:
                entries["created_utc"] = _utc_now()
            entries["last_session_utc"] = _utc_now()
            self._db.executemany(
                "INSERT OR REPLACE INTO meta (key, value) VALUES (?, ?)", entries.items()
            )
        self.session = session
        return session

    # ----------------------------------------------------------------- rows
    def done(self, include_failed: bool = True) -> set[int]:
        """Indices of the stored variants (ok, and failed unless ``include_failed`` is False)."""
        query = "SELECT variant FROM variants"
        if not include_failed:
            query += " WHERE status = 'ok'"
        return {row[0] for row in self._db.execute(query)}

    def record(self, outcomes: Iterable, replace: bool = False) -> int:
        """Store finished variants in one transaction; returns how many rows were written.

        A variant already stored is left as it is (a worker result that arrives twice is not
        counted twice) unless ``replace`` (retrying failed variants).
        """
        verb = "INSERT OR REPLACE" if replace else "INSERT OR IGNORE"
        rows = [
            (
                o.index,
                o.label,
                o.status,
                _dumps(o.inputs),
                _dumps(o.outputs) if o.outputs is not None else None,
                o.error,
                o.seed,
                o.started_utc,
                o.wall_time_s,
                o.cpu_time_s,
                o.worker,
                self.session,
                o.attempts,
                o.version,
                o.case_hash,
            )
            for o in outcomes
        ]
        if not rows:
            return 0
        with self._transaction():
            before = self._db.total_changes
            self._db.executemany(
                f"{verb} INTO variants (variant, label, status, inputs, outputs, error, seed, "
                "started_utc, wall_time_s, cpu_time_s, worker, session, attempts, "
                "riser_cli_version, case_hash) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                rows,
            )
            return self._db.total_changes - before

    def rows(self) -> Iterator[Row]:
        """Every stored variant, by index."""
        cursor = self._db.execute(
            "SELECT variant, label, status, inputs, outputs, error, seed, started_utc, "
            "wall_time_s, cpu_time_s, worker, session, attempts, riser_cli_version, case_hash "
            "FROM variants ORDER BY variant"
        )
        for r in cursor:
            yield Row(
                variant=r[0],
                label=r[1],
                status=r[2],
                inputs=json.loads(r[3]),
                outputs=json.loads(r[4]) if r[4] else {},
                error=r[5],
                seed=r[6],
                started_utc=r[7],
                wall_time_s=r[8],
                cpu_time_s=r[9],
                worker=r[10],
                session=r[11],
                attempts=r[12],
                riser_cli_version=r[13],
                case_hash=r[14],
            )

    def counts(self) -> dict[str, int]:
        """Stored variants per status."""
        return dict(self._db.execute("SELECT status, COUNT(*) FROM variants GROUP BY status"))

    # ----------------------------------------------------------------- helpers
    def _transaction(self):
        return _Transaction(self._db)


class _Transaction:
    """BEGIN IMMEDIATE ... COMMIT, rolled back on any exception (Ctrl-C included)."""

    def __init__(self, db: sqlite3.Connection):
        self.db = db

    def __enter__(self):
        self.db.execute("BEGIN IMMEDIATE")
        return self.db

    def __exit__(self, exc_type, *_):
        if exc_type is None:
            self.db.execute("COMMIT")
        else:
            self.db.execute("ROLLBACK")
        return False


def _utc_now() -> str:
    return time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())
