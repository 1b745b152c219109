"""The batched evaluator: navigators over suites or random configurations, and metrics."""
