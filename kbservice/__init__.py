"""kbservice."""
