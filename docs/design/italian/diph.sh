for v in lp_diphone pc_diphone; do
  while IFS= read -r line; do
    printf '%s' "$line" | iconv -f utf8 -t latin1 > /tmp/it-research/line.txt
    msg=$(nice -n 19 text2wave -eval "(voice_$v)" /tmp/it-research/line.txt -o /tmp/it-research/line.wav 2>&1 | sort -u | tr '\n' ' ')
    echo "$v | $line | ${msg:-ok}"
  done < /tmp/it-research/banca-it.txt
done
