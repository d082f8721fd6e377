# lscnn service image: slim, non-root, runtime dependencies only (no training stack),
# with the shipped models. Parallelism comes from LSCNN_WORKERS; BLAS stays
# single-threaded (LSCNN_BLAS_THREADS=1, the service's default) so that concurrent
# jobs and onnxruntime do not oversubscribe the cores.
#   docker compose -f docker/compose.yaml up
FROM python:3.11-slim

ENV PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    PIP_NO_CACHE_DIR=1 \
    LSCNN_CACHE_DIR=/data/cache

WORKDIR /app
# libGL for pymeshlab (ball pivoting triangulates point clouds); no X server is used
RUN apt-get update \
    && apt-get install -y --no-install-recommends libgl1 libglx0 libgomp1 \
    && rm -rf /var/lib/apt/lists/*
COPY pyproject.toml README.md ./
COPY lscnn ./lscnn
COPY docker/install.sh /usr/local/bin/lscnn-install
# a regular (non-editable) install of lscnn[serve]: the shipped models are package data
RUN sh /usr/local/bin/lscnn-install /app \
    && useradd --create-home --uid 10001 lscnn \
    && mkdir -p /data/cache && chown lscnn:lscnn /data/cache

USER lscnn
EXPOSE 8000
VOLUME ["/data/cache"]
HEALTHCHECK --interval=30s --timeout=5s --start-period=20s --retries=3 \
  CMD ["python", "-c", "import sys, urllib.request; sys.exit(urllib.request.urlopen('http://127.0.0.1:8000/healthz', timeout=4).status != 200)"]
CMD ["lscnn", "serve", "--host", "0.0.0.0", "--port", "8000"]
