// A file name whose extension is neither a picture nor a mesh format.
Print "mesh.xyz"; // expect error line 2, column 1: Print "mesh.xyz": unknown format (pictures: .png, .jpg, .svg, .pdf, .eps; or a mesh format)
