"""The lscnn web service: FastAPI routes over the core library and the model registry."""
