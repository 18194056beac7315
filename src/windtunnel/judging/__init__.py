"""A file judged as the commands judge it: read with the options as typed, on the day as typed, its stages and
configurations; the commands and the studies (batch) show what it gives."""
