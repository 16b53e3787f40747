//! Planar projected shadows through the shadow matrix `S = (P.L) I - L P^T`.
