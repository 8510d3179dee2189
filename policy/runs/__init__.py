"""One direction end to end: in process, over the peers, its record, its story and its picture."""
