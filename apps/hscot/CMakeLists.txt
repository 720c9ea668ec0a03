# The hscot command-line tool: a thin layer that parses options and calls the library.
add_executable(hscot_cli
  DemoCommand.cpp
  EnvCommands.cpp
  AnalyzeCommand.cpp
  AnswersCommand.cpp
  BlindSpotsAnalysis.cpp
  FeedbackCommand.cpp
  Interrupt.cpp
  MdpSource.cpp
  QueriesCommand.cpp
  ReportCommand.cpp
  RunCommand.cpp
  ServeCommand.cpp
  SlurmCommand.cpp
  SolveCommand.cpp
  main.cpp
)
set_target_properties(hscot_cli PROPERTIES OUTPUT_NAME hscot)
target_link_libraries(hscot_cli PRIVATE hscot::hscot hscot::study CLI11::CLI11)
hscot_set_warnings(hscot_cli)
hscot_precompile_headers(hscot_cli <CLI/CLI.hpp>)
