"""The HTTP edge: FastAPI app factory, routes, request/response models, the error handler."""
