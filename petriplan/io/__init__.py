"""Reading and writing files: atomic writes, plan JSON, importers."""
