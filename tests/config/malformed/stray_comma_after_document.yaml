# expect: the scene must be a mapping of keys, got a list
# Found by the fuzzer: YAML::LoadAll never returned on a stray comma after a document.
[0]  # <- error
,0
