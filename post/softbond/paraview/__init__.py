"""ParaView scripts of the toolkit: pvbatch renders and the GUI crack view (post/softbond/paraview/README.md)."""
