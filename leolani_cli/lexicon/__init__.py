"""Lexical knowledge the layers share: WordNet's nouns and the brain classes they fall under.

Importing this package does no work; the tables load on first use.
"""
