# client-agent/runtime
