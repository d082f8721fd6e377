# docker compose -f docker/compose.yaml up   ->  http://127.0.0.1:8000/docs
services:
  lscnn:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: lscnn:0.1.0
    ports:
      - "127.0.0.1:8000:8000"
    environment:
      LSCNN_CACHE_DIR: /data/cache
      LSCNN_WORKERS: "2"
      LSCNN_QUEUE_SIZE: "8"
      LSCNN_MAX_UPLOAD_BYTES: "67108864"
      LSCNN_MAX_VERTICES: "250000"
    volumes:
      - lscnn-cache:/data/cache
    restart: unless-stopped

volumes:
  lscnn-cache: {}
