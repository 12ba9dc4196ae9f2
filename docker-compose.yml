# One match on one machine: rcssserver, one brain, two teams of proxies.
#
#   RCSSSERVER_IMAGE=<your rcssserver image> docker-compose up --build
#
# rcssserver is not built here: name an image that runs it (its entrypoint
# must accept rcssserver's server::... options, or set RCSSSERVER_COMMAND).
# Stats of every player land in the `stats` volume, the brain's decision
# trace in `traces` (read both with tools/report/ss2d-report).
# Variables: LEFT_TEAM, RIGHT_TEAM, MATCH_ID, PLAYERS (per team, 1..11),
# SS2D_ADMIN_TOKEN (enables the admin service), BRAIN_WORKERS,
# RCSSSERVER_COMMAND.
services:
  rcssserver:
    image: ${RCSSSERVER_IMAGE:?set RCSSSERVER_IMAGE to an image that runs rcssserver}
    command: ${RCSSSERVER_COMMAND:-rcssserver server::auto_mode=true server::synch_mode=true server::game_log_dir=/logs server::text_log_dir=/logs}
    volumes:
      - logs:/logs
    ports:
      # Monitors (rcssmonitor) connect here from the host.
      - "6000:6000/udp"

  brain:
    build:
      context: .
      dockerfile: deploy/Dockerfile.brain
    image: ss2d-brain:latest
    command:
      - --workers=${BRAIN_WORKERS:-0}
      - --decision_trace=/traces/${MATCH_ID:-match-1}.jsonl
      - --strategy_dir=/etc/ss2d/strategies
    environment:
      SS2D_ADMIN_TOKEN: ${SS2D_ADMIN_TOKEN:-}
    volumes:
      - traces:/traces
      # Edit a file in ./strategies and the brain reloads it (--strategy_poll).
      - ./strategies:/etc/ss2d/strategies:ro
    ports:
      - "127.0.0.1:50051:50051"
      - "127.0.0.1:9464:9464"
    healthcheck:
      # The gRPC port accepts connections (bash's /dev/tcp; no probe binary).
      test: ["CMD", "bash", "-c", "exec 3<>/dev/tcp/127.0.0.1/50051"]
      interval: 2s
      timeout: 2s
      retries: 15

  left:
    build:
      context: .
      dockerfile: deploy/Dockerfile.agent
    image: ss2d-agent:latest
    command: ["-h", "rcssserver", "-p", "6000", "-t", "${LEFT_TEAM:-left}",
              "-n", "${PLAYERS:-11}", "--brain", "brain:50051",
              "--match-id", "${MATCH_ID:-match-1}", "--stats-dir", "/stats"]
    volumes:
      - stats:/stats
    depends_on:
      rcssserver:
        condition: service_started
      brain:
        condition: service_healthy

  right:
    build:
      context: .
      dockerfile: deploy/Dockerfile.agent
    image: ss2d-agent:latest
    command: ["-h", "rcssserver", "-p", "6000", "-t", "${RIGHT_TEAM:-right}",
              "-n", "${PLAYERS:-11}", "--brain", "brain:50051",
              "--match-id", "${MATCH_ID:-match-1}", "--stats-dir", "/stats"]
    volumes:
      - stats:/stats
    depends_on:
      # The left team connects first, so it gets the left side.
      left:
        condition: service_started
      brain:
        condition: service_healthy

volumes:
  logs:
  stats:
  traces:
