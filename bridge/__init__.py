"""The wire: key expressions, validated message schemas, Zenoh session helpers, robot bridges."""
