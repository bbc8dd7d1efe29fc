solver("fd")
set("alpha0", 2)
advance(0.1)
print(diagnostics().flux)
