name: spinlab

services:
  api:
    build:
      context: .
      dockerfile: Dockerfile
    image: spinlab:latest
    command: ["spinlab", "serve", "--host", "0.0.0.0", "--port", "8000"]
    environment:
      SPINLAB_DATABASE_URL: postgresql+psycopg://spinlab:${POSTGRES_PASSWORD:-spinlab}@db:5432/spinlab
    ports:
      - "${PORT:-8000}:8000"
    depends_on:
      db:
        condition: service_healthy
    restart: unless-stopped

  db:
    image: postgres:16-alpine
    environment:
      POSTGRES_USER: spinlab
      POSTGRES_PASSWORD: ${POSTGRES_PASSWORD:-spinlab}
      POSTGRES_DB: spinlab
    volumes:
      - pgdata:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U spinlab -d spinlab"]
      interval: 5s
      timeout: 3s
      retries: 20
    restart: unless-stopped

volumes:
  pgdata:
