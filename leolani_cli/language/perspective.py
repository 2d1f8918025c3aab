"""Collects the perspective of an utterance (certainty, polarity, sentiment, emotion, cues)."""

from __future__ import annotations

from dataclasses import dataclass, field

from leolani_cli.language.analysis import PerspectiveAnalysis


@dataclass
class Stance:
    """The perspective cues found while parsing one utterance."""

    certainty: float = 1.0
    polarity: int = 1
    sentiment: float = 0.0
    emotion: str | None = None
    cues: list[str] = field(default_factory=list)

    def cue(self, word: str) -> None:
        """Records a cue word once."""
        if word not in self.cues:
            self.cues.append(word)

    def negate(self) -> None:
        """A negation: "not", "never", "no longer"."""
        self.polarity = -self.polarity
        self.cue("not")

    def doubt(self, certainty: float, cue: str | None = None) -> None:
        """A certainty marker; the least certain marker wins."""
        self.certainty = min(self.certainty, certainty)
        if cue:
            self.cue(cue)

    def feel(self, sentiment: float) -> None:
        """A sentiment word; the strongest wins."""
        if abs(sentiment) > abs(self.sentiment):
            self.sentiment = sentiment

    def result(self) -> PerspectiveAnalysis:
        """The perspective; a negated sentiment is negative (denying you hate it is no liking)."""
        sentiment = self.sentiment
        if sentiment and self.polarity < 0:
            sentiment = -1.0
        return PerspectiveAnalysis(round(self.certainty, 2), self.polarity, sentiment, self.emotion)
