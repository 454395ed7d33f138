# `docker compose up` serves Gearspace on http://127.0.0.1:8000, like `make run`.
services:
  gearspace:
    build: .
    image: gearspace:latest
    ports:
      - "127.0.0.1:8000:8000"
    environment:
      # The defaults of `make run`; see the README's configuration table.
      GEARSPACE_TIMEOUT_SECONDS: "30"
      GEARSPACE_MAX_BODY_BYTES: "1048576"
      GEARSPACE_MAX_COMPONENTS: "500"
      GEARSPACE_CACHE_SIZE: "128"
      GEARSPACE_CACHE_BYTES: "268435456"
      GEARSPACE_CORS_ORIGINS: ""
      GEARSPACE_LOG_LEVEL: "info"
    restart: unless-stopped
