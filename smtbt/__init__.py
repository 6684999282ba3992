"""smtbt: synthesize and verify robot Behavior Trees against LTL specifications.

Data flows one way: parse -> mission/tree -> transition system -> engine -> result -> CLI.
"""

__version__ = "0.1.0"
