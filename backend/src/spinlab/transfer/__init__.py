"""Backups: ``spinlab export FILE`` writes every stored row to one file, ``spinlab import
FILE`` restores it into an empty database; see :mod:`spinlab.transfer.archive`."""

from spinlab.transfer.archive import (
    ArchiveError,
    ExportSummary,
    export_database,
    import_database,
)

__all__ = ["ArchiveError", "ExportSummary", "export_database", "import_database"]
