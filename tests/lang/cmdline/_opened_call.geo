// Opened after open_clears_macros.geo (-open): its macro M is gone.
Call M;
