# C types and descriptors generated from the IDL by Cyclone's idlc.
idlc_generate(TARGET fsi_idl FILES Fsi.idl WARNINGS no-implicit-extensibility)
