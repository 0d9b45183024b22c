"""The API's routes, one module per resource; each holds one `router`."""
