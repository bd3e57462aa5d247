"""Writers: tables (CSV, JSON, Markdown), plots and provenance."""
