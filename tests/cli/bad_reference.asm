; REFERENCE: exact
span: ret
