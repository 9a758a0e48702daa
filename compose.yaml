# AUVSIM on a small cluster: two service replicas on one PostgreSQL database, their simulations,
# study chunks and derivative jobs on a Dask scheduler and two Dask workers, all from the
# project's image (Dockerfile) but PostgreSQL (the official image). docs/cluster-dask.md.
#
#   POSTGRES_PASSWORD=… docker compose up --build -d        (or podman-compose)
#   docker compose run --rm service auvsim keys create --team NAME    # bound to 0.0.0.0: a key first
#
# The services stay the only writers of the database; the workers never see it (no credentials).
name: auvsim

x-image: &image
  image: localhost/auvsim:latest
  build: .
  restart: unless-stopped  # a worker ends with its scheduler: both come back (docs/cluster-dask.md)

services:
  postgres:
    image: postgres:15
    restart: unless-stopped
    environment:
      POSTGRES_USER: auvsim
      POSTGRES_DB: auvsim
      POSTGRES_PASSWORD: ${POSTGRES_PASSWORD:?set POSTGRES_PASSWORD}
    volumes:
      - postgres-data:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD", "pg_isready", "-U", "auvsim", "-d", "auvsim"]
      interval: 5s
      timeout: 5s
      retries: 10

  scheduler:
    <<: *image
    command: ["dask", "scheduler", "--host", "0.0.0.0", "--port", "8786", "--dashboard-address", ":8787"]
    healthcheck:
      test: ["CMD", "python3", "-c", "import socket; socket.create_connection(('127.0.0.1', 8786), 4)"]
      interval: 10s
      timeout: 5s
      retries: 5

  worker:
    <<: *image
    # one process, one thread: one chunk at a time per worker (a core each); the nanny restarts a
    # worker that dies, and the service's plugin warms the compiled kernel in it
    command: ["dask", "worker", "tcp://scheduler:8786", "--nworkers", "1", "--nthreads", "1"]
    deploy:
      replicas: 2
    depends_on:
      scheduler:
        condition: service_healthy
    healthcheck:
      disable: true

  service:
    <<: *image
    command: ["auvsim", "serve"]
    environment:
      AUVSIM_DATABASE_URL: postgresql+psycopg://auvsim:${POSTGRES_PASSWORD:?set POSTGRES_PASSWORD}@postgres:5432/auvsim
      AUVSIM_DASK_SCHEDULER: tcp://scheduler:8786
      AUVSIM_WORKERS: "2"  # simulation jobs in flight on the cluster, per replica
      AUVSIM_STUDY_WORKERS: "2"  # study chunks in flight on the cluster, per replica
    ports:
      - "8000-8001:8000"
    deploy:
      replicas: 2
    depends_on:
      postgres:
        condition: service_healthy
      scheduler:
        condition: service_healthy

volumes:
  postgres-data:
