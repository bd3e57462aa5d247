"""Analytic sufficient conditions and expectations from the papers, used as cross-checks."""
