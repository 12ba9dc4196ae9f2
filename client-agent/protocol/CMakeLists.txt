# client-agent/protocol
