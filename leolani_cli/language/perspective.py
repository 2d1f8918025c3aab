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
    source: str | None = None  # hearsay: the original source (a triple element), None for the speaker
    intensified: bool = False  # "a lot", "really", "so much": a liking at its strongest
    moderated: bool = False  # "not ... much": a denied liking is a mild dislike
    groups: list[tuple[str, ...]] = field(default_factory=list)  # people mentioned together
    holder: str | None = None  # a question's "Is Sven sure that P?": whose perspective is asked

    def undo_negation(self) -> None:
        """ "not sure" is a hedge, not a denial: the negation the copula took goes back."""
        self.polarity = -self.polarity
        if "not" in self.cues:
            self.cues.remove("not")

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
        if sentiment > 0 and self.intensified:
            sentiment = 1.0
        if sentiment and self.polarity < 0:
            sentiment = -0.5 if self.moderated and sentiment > 0 else -1.0
        return PerspectiveAnalysis(round(self.certainty, 2), self.polarity, sentiment, self.emotion)
