"""Curves and surfaces built from data or classic forms: fitting, cubics, conics."""
