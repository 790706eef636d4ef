# What llmbt takes for each robot kind a map names (<robot kind="...">) when a command or a
# pipeline::Resources is not told otherwise. Paths are relative to this data folder. A robot of
# your own: point its kind at your ATL, parser model, prompts, filter and perception settings.
fixed_manipulator:
  atl: atl/fixed_manipulator.yaml
  parser_model: models/parser
  keywords: parser/keywords.yaml
  prompts: prompts
  filter: reasoning/filter.yaml
  offline_writer: reasoning/offline.yaml
  perception: perception
mobile_manipulator:
  atl: atl/mobile_manipulator.yaml
  parser_model: models/parser
  keywords: parser/keywords.yaml
  prompts: prompts
  filter: reasoning/filter.yaml
  offline_writer: reasoning/offline.yaml
  perception: perception
