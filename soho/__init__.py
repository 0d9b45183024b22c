"""soho."""
