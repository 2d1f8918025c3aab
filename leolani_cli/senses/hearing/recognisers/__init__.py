"""The speech recognisers, each registered by name in `leolani_cli.senses.hearing.recognition`."""
