#!/bin/sh
# The image's install step, also run as a plain script by tests/e2e/test_docker.py:
#   sh docker/install.sh SRC_DIR     (inside the image SRC_DIR is /app)
# Installs lscnn with its runtime dependencies only: no torch, no training extras.
set -eu
src=${1:-/app}
python -m pip install --no-cache-dir --upgrade pip
python -m pip install --no-cache-dir "$src[serve]"
# the service must not need torch at run time
if python -c "import torch" 2>/dev/null; then
  echo "torch is installed in the service environment" >&2
  exit 1
fi
python -c "import lscnn, lscnn.service.app, onnxruntime; print('lscnn', lscnn.__version__, 'ok')"
# point clouds are triangulated by pymeshlab in a child process: it must load here
python -c "import pymeshlab"
# the viewer's built files must be in the installed package (package data)
python -c "import sys, importlib.resources as r; sys.exit(0 if (r.files('lscnn') / 'service' / 'static' / 'viewer.js').is_file() else 'viewer static files missing from the installed package')"
# so must the shipped models: the registry serves them from the package
python -c "import sys; from lscnn.registry import ModelRegistry; names = ModelRegistry.discover().names(); sys.exit(0 if 'lscnn2_fmap' in names else f'shipped models missing: {names}')"
