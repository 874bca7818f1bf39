ridersim_library(report LINKS render
  SOURCES output_file.cpp csv_writer.cpp mot_writer.cpp folder_lock.cpp run_folder.cpp csv_header.cpp html_report.cpp
          plot.cpp run_plots.cpp child_process.cpp video_encoder.cpp csv_table.cpp
          run_verdict.cpp base64.cpp)
