# service/behavior
